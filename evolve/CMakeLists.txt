# The run directory's shared files (population CSV, gen-NNN.csv names, the
# non-dominated set): the standard library and base only, for report/ too.
add_library(micro3d_run_directory STATIC measures_csv.cpp run_directory.cpp)
target_include_directories(micro3d_run_directory PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_run_directory PUBLIC micro3d_base)

# The generic engine (knows no game): problem.hpp, pareto, variation, nsga2,
# parallel, run files and the run driver; co-evolution of two populations over
# a two-player game, its run driver and progress measures; the ZDT test problems.
add_library(micro3d_nsga2 STATIC
  background_writer.cpp codings.cpp evolution_run.cpp interrupt.cpp nsga2.cpp parallel.cpp pareto.cpp progress.cpp
  run_files.cpp variation.cpp zdt.cpp
  coevolution.cpp coevolution_files.cpp coevolution_measures.cpp coevolution_run.cpp knee.cpp
  opponent_selection.cpp)
target_include_directories(micro3d_nsga2 PUBLIC ${PROJECT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(micro3d_nsga2 PUBLIC micro3d_base micro3d_run_directory Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)

# The paper's problem and experiments: join the configuration and the
# simulator to the engine.
add_library(micro3d_evolve STATIC coevolution_setup.cpp evaluation_backend.cpp experiment_setup.cpp
  front_selection.cpp micro_game.cpp micro_problem.cpp run_yaml.cpp)
target_compile_definitions(micro3d_evolve PRIVATE MICRO3D_VERSION="${PROJECT_VERSION}")
target_link_libraries(micro3d_evolve PUBLIC micro3d_nsga2 micro3d_loaders micro3d_sim PRIVATE yaml-cpp)
