# Master/worker evaluation over MPI (docs/CLUSTER.md). The messages, the
# recipes, rank 0's dispatcher, its back-end and the worker loop know no MPI
# (they talk to cluster/transport.hpp) and are tested alone; the transport
# and the session over MPI are compiled only where CMake finds MPI, and a
# build without it gets the session of one plain process.
add_library(micro3d_cluster STATIC cluster_backend.cpp dispatcher.cpp micro_recipe.cpp worker.cpp)
target_link_libraries(micro3d_cluster PUBLIC micro3d_micro micro3d_loaders Threads::Threads)

option(MICRO3D_MPI "Build master/worker evaluation over MPI when MPI is found" ON)
if(MICRO3D_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(MICRO3D_MPI AND MPI_CXX_FOUND)
  message(STATUS "micro3d: MPI ${MPI_CXX_VERSION} found: under mpirun, worker ranks play the skirmishes")
  add_library(micro3d_cluster_session STATIC mpi_session.cpp mpi_transport.cpp)
  target_link_libraries(micro3d_cluster_session PUBLIC micro3d_cluster PRIVATE MPI::MPI_CXX)
  set(MICRO3D_HAVE_MPI ON PARENT_SCOPE)
else()
  message(STATUS "micro3d: no MPI: one process only (install libopenmpi-dev for clusters)")
  add_library(micro3d_cluster_session STATIC local_session.cpp)
  target_link_libraries(micro3d_cluster_session PUBLIC micro3d_cluster)
  set(MICRO3D_HAVE_MPI OFF PARENT_SCOPE)
endif()
