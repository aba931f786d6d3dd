# The generic engine, which knows no game (docs/EVOLUTION.md): the problem
# interface, codings and variation, NSGA-II and its Pareto tools, parallel
# evaluation, the ZDT test problems, the two-player game interface,
# co-evolution of two populations over it, opponent selection and the
# progress measures. The standard library and base only; no files.
add_library(micro3d_nsga2 STATIC codings.cpp coevolution.cpp coevolution_measures.cpp knee.cpp
  nsga2.cpp opponent_selection.cpp parallel.cpp pareto.cpp variation.cpp zdt.cpp)
target_include_directories(micro3d_nsga2 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_nsga2 PUBLIC micro3d_base Threads::Threads)
