# The paper's problem (docs/EVOLUTION.md): the micro problem and the micro
# game over the simulator, the set-up of an experiment and of a co-evolution
# from their files, the evaluation back end, front selection and run.yaml.
# Joins the configuration (loaders/) and the simulator (sim/) to the engine.
add_library(micro3d_micro STATIC coevolution_setup.cpp evaluation_backend.cpp experiment_setup.cpp
  evaluation_batches.cpp front_selection.cpp micro_game.cpp micro_problem.cpp run_yaml.cpp)
target_compile_definitions(micro3d_micro PRIVATE MICRO3D_VERSION="${PROJECT_VERSION}")
target_link_libraries(micro3d_micro PUBLIC micro3d_rundir micro3d_nsga2 micro3d_loaders micro3d_sim
  PRIVATE yaml-cpp)
