find_package(GTest REQUIRED)
include(GoogleTest)

add_library(micro3d_test_support STATIC cli_runner.cpp test_files.cpp test_support.cpp
  tiny_configs.cpp)
target_link_libraries(micro3d_test_support PUBLIC micro3d_loaders micro3d_sim GTest::gtest)
target_compile_definitions(micro3d_test_support PUBLIC
  MICRO3D_TEST_CONFIG_DIR="${MICRO3D_CONFIG_DIR}"
  MICRO3D_BINARY="$<TARGET_FILE:micro3d>")

set(MICRO3D_TESTS
  chromosome_test
  potential_fields_test
  movement_test
  weapons_test
  mechanics_test
  influence_map_test
  scenario_test
  skirmish_test
  mixed_sides_test
  config_test
  cli_test
  pareto_test
  variation_test
  nsga2_test
  evolve_test
  replay_cli_test
  experiment_cli_test
  evaluate_cli_test
  sweep_cli_test)
foreach(test ${MICRO3D_TESTS})
  add_executable(${test} ${test}.cpp)
  target_link_libraries(${test} PRIVATE micro3d_test_support GTest::gtest_main)
  gtest_discover_tests(${test} DISCOVERY_TIMEOUT 60)
endforeach()
add_dependencies(cli_test micro3d)
add_dependencies(replay_cli_test micro3d)
add_dependencies(experiment_cli_test micro3d)
add_dependencies(evaluate_cli_test micro3d)
add_dependencies(sweep_cli_test micro3d)
# Checks of experiment directories shared by the experiment's CLI tests.
add_library(micro3d_experiment_checks STATIC experiment_checks.cpp)
target_link_libraries(micro3d_experiment_checks PUBLIC micro3d_test_support micro3d_rundir
  micro3d_replay_index micro3d_replays PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(experiment_cli_test PRIVATE micro3d_experiment_checks)
# The baseline chain at the quick scale, run once and checked stage by stage:
# one ctest test (the cases share the experiment's directory).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EXPERIMENT_TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(experiment_stages_test experiment_stages_test.cpp)
target_link_libraries(experiment_stages_test PRIVATE micro3d_experiment_checks micro3d_experiment
  micro3d_nsga2 micro3d_loaders nlohmann_json::nlohmann_json PkgConfig::EXPERIMENT_TEST_CAIRO
  GTest::gtest_main)
add_dependencies(experiment_stages_test micro3d micro3d-render)
add_test(NAME experiment_stages COMMAND experiment_stages_test)
# The experiment library in-process: the stage rule, the choice of videos,
# finding the renderer, generated experiment files.
add_executable(experiment_test experiment_test.cpp)
target_link_libraries(experiment_test PRIVATE micro3d_experiment micro3d_test_support
  GTest::gtest_main)
gtest_discover_tests(experiment_test DISCOVERY_TIMEOUT 60)
# The sweep's designs, edits and effects, and the paper's claims, in-process.
add_executable(sweep_test sweep_test.cpp)
target_link_libraries(sweep_test PRIVATE micro3d_experiment micro3d_report micro3d_test_support
  GTest::gtest_main)
gtest_discover_tests(sweep_test DISCOVERY_TIMEOUT 60)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(replay_cli_test PRIVATE micro3d_replays micro3d_replay_index
                      nlohmann_json::nlohmann_json)
target_link_libraries(evaluate_cli_test PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(pareto_test PRIVATE micro3d_nsga2 micro3d_rundir)
target_link_libraries(variation_test PRIVATE micro3d_nsga2)
target_link_libraries(nsga2_test PRIVATE micro3d_nsga2)
target_link_libraries(evolve_test PRIVATE micro3d_micro)
# Co-evolution: the generic engine on constructed games, the micro game's
# runs in-process, and the command line.
add_executable(coevolution_test coevolution_test.cpp)
target_link_libraries(coevolution_test PRIVATE micro3d_micro micro3d_test_support
  GTest::gtest_main)
gtest_discover_tests(coevolution_test DISCOVERY_TIMEOUT 60)
add_executable(coevolve_cli_test coevolve_cli_test.cpp)
target_link_libraries(coevolve_cli_test PRIVATE micro3d_test_support GTest::gtest_main)
add_dependencies(coevolve_cli_test micro3d)
gtest_discover_tests(coevolve_cli_test DISCOVERY_TIMEOUT 60)
# micro3d experiment coevolution on a shrunk quick scale: every stage's
# files, videos decoding, and resuming doing nothing.
add_executable(experiment_coevolution_cli_test experiment_coevolution_cli_test.cpp)
target_link_libraries(experiment_coevolution_cli_test PRIVATE micro3d_experiment_checks
  GTest::gtest_main)
add_dependencies(experiment_coevolution_cli_test micro3d micro3d-render)
gtest_discover_tests(experiment_coevolution_cli_test DISCOVERY_TIMEOUT 60)

# The gallery: its page writer in-process, then both experiments on a shrunk
# quick scale (one ctest test: the cases share the experiments), then each
# page checked in headless Chromium over the DevTools protocol
# (tests/browser/gallery_check.py), skipped (exit 77) when there is none.
add_executable(gallery_test gallery_test.cpp)
target_link_libraries(gallery_test PRIVATE micro3d_report micro3d_experiment_checks
  nlohmann_json::nlohmann_json GTest::gtest_main)
set(GALLERY_TEST_DIR "${CMAKE_CURRENT_BINARY_DIR}/gallery-test")
target_compile_definitions(gallery_test PRIVATE MICRO3D_GALLERY_TEST_DIR="${GALLERY_TEST_DIR}")
add_dependencies(gallery_test micro3d micro3d-render)
add_test(NAME gallery COMMAND gallery_test)
set_tests_properties(gallery PROPERTIES FIXTURES_SETUP gallery_pages TIMEOUT 900)
find_package(Python3 COMPONENTS Interpreter)
foreach(kind paper coevolution)
  add_test(NAME gallery_browser_${kind}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/gallery_check.py
                   ${GALLERY_TEST_DIR}/${kind}/gallery/index.html)
  set_tests_properties(gallery_browser_${kind} PROPERTIES FIXTURES_REQUIRED gallery_pages
                       SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()

# Formatting is part of the suite: a file clang-format would change fails it.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME clang_format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
endif()

# The layout is part of the suite: an include against the flow, or of an
# outside library a folder may not use, fails it (scripts/check-layout).
add_test(NAME layout.include_rules COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout_check.sh)
# scripts/check-bits, the rule a speed-up lands by (README), must tell a
# binary from one whose outputs differ.
add_test(NAME scripts.check_bits COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_bits_test.sh
                                         $<TARGET_FILE:micro3d>)

# The base layer: the standard library only.
add_executable(base_test base_test.cpp)
target_link_libraries(base_test PRIVATE micro3d_base GTest::gtest_main)
gtest_discover_tests(base_test DISCOVERY_TIMEOUT 60)

# The replay format and its analyses depend on the standard library only.
add_executable(behaviour_test behaviour_test.cpp)
target_link_libraries(behaviour_test PRIVATE micro3d_replays GTest::gtest_main)
gtest_discover_tests(behaviour_test DISCOVERY_TIMEOUT 60)
add_executable(replay_format_test replay_format_test.cpp)
target_link_libraries(replay_format_test PRIVATE micro3d_replays GTest::gtest_main)
target_compile_definitions(replay_format_test PRIVATE
  MICRO3D_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(replay_format_test DISCOVERY_TIMEOUT 60)
# The real coding and the convergence metric need the generic engine only.
add_executable(real_coding_test real_coding_test.cpp)
target_link_libraries(real_coding_test PRIVATE micro3d_nsga2 GTest::gtest_main)
gtest_discover_tests(real_coding_test DISCOVERY_TIMEOUT 60)
add_executable(nsga2_bench_cli_test nsga2_bench_cli_test.cpp)
target_link_libraries(nsga2_bench_cli_test PRIVATE micro3d_test_support GTest::gtest_main)
add_dependencies(nsga2_bench_cli_test micro3d)
gtest_discover_tests(nsga2_bench_cli_test DISCOVERY_TIMEOUT 60)
# The run directory's reader and writer: the standard library and base only.
add_executable(run_directory_test run_directory_test.cpp)
target_link_libraries(run_directory_test PRIVATE micro3d_rundir GTest::gtest_main)
gtest_discover_tests(run_directory_test DISCOVERY_TIMEOUT 60)
# index.json's writer against its reader, and a member's replay read back.
add_executable(replay_index_test replay_index_test.cpp)
target_link_libraries(replay_index_test PRIVATE micro3d_replay_index micro3d_replays
  micro3d_test_support GTest::gtest_main)
gtest_discover_tests(replay_index_test DISCOVERY_TIMEOUT 60)
# A replay's summary as the simulator's outcome, and both sides' objectives.
add_executable(recorder_outcome_test recorder_outcome_test.cpp)
target_link_libraries(recorder_outcome_test PRIVATE micro3d_recorder micro3d_test_support
  GTest::gtest_main)
gtest_discover_tests(recorder_outcome_test DISCOVERY_TIMEOUT 60)
add_executable(recorder_test recorder_test.cpp)
target_link_libraries(recorder_test PRIVATE micro3d_recorder micro3d_test_support GTest::gtest_main)
gtest_discover_tests(recorder_test DISCOVERY_TIMEOUT 60)

add_subdirectory(fuzz)
add_subdirectory(render)
add_subdirectory(report)
# Master/worker evaluation (issue 14): the protocol in-process, and (where
# MPI was found) micro3d under mpirun. Open MPI refuses to run as root unless
# told; the variables are set for this test only, not for the machine.
add_executable(cluster_test cluster_test.cpp)
target_link_libraries(cluster_test PRIVATE micro3d_cluster micro3d_test_support GTest::gtest_main)
gtest_discover_tests(cluster_test DISCOVERY_TIMEOUT 60)
if(MICRO3D_HAVE_MPI)
  add_executable(mpi_cli_test mpi_cli_test.cpp)
  target_link_libraries(mpi_cli_test PRIVATE micro3d_test_support GTest::gtest_main)
  add_dependencies(mpi_cli_test micro3d)
  add_test(NAME mpi_cli COMMAND mpi_cli_test)
  # Under scripts/test --sanitize, LeakSanitizer reports what Open MPI 4.1
  # allocates in its components and never frees; it unloads them in
  # MPI_Finalize, so the frames show as "<unknown module>" and no
  # suppression can name them. Leak checking is off for these runs only
  # (AddressSanitizer's other errors still abort); the protocol's code is
  # leak-checked by cluster_test over in-process transports.
  set_tests_properties(mpi_cli PROPERTIES TIMEOUT 1800 ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_rmaps_base_oversubscribe=1;ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
