# The run directory (docs/EVOLUTION.md, "The run directory"): the one reader
# and writer of its files (populations, fronts, checkpoints, measures), its
# progress lines and interrupt handling, and the run drivers that create,
# resume and finish an evolution or a co-evolution run in it. Stands on the
# generic engine (nsga2/) and base; knows no game.
add_library(micro3d_rundir STATIC background_writer.cpp coevolution_files.cpp coevolution_run.cpp
  evolution_run.cpp interrupt.cpp run_lifecycle.cpp measures_csv.cpp progress.cpp run_directory.cpp run_files.cpp)
target_include_directories(micro3d_rundir PUBLIC ${PROJECT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(micro3d_rundir PUBLIC micro3d_nsga2 micro3d_base Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)
