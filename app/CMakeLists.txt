find_package(nlohmann_json 3 REQUIRED)

# The command line: a thin main and one file per subcommand; the work is in
# the libraries (the experiment's in micro3d_experiment).
add_executable(micro3d main.cpp cli_support.cpp coevolve_command.cpp coevolve_measures_command.cpp
  run_command.cpp
  evaluate_command.cpp evolve_command.cpp
  experiment_command.cpp gallery_command.cpp nsga2_bench_command.cpp output_file.cpp plot_command.cpp
  record_command.cpp replay_command.cpp simulate_command.cpp sweep_command.cpp)
target_link_libraries(micro3d PRIVATE micro3d_experiment micro3d_cluster_session micro3d_micro micro3d_recorder
  micro3d_report micro3d_loaders micro3d_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(micro3d PRIVATE MICRO3D_VERSION="${PROJECT_VERSION}")
# Every command file includes CLI11, which is header-only, and generating
# its code took 8 of a command file's 13 seconds at -O3; compiled in two
# batches, CLI11's code is generated twice instead of 16 times (the
# programs' build on two cores: 261 s instead of 356; docs/PERFORMANCE.md).
set_target_properties(micro3d PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
