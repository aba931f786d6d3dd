# figure_test: the report library, and `micro3d plot` run in-process (its
# sources are compiled in: app/ is an executable, not a library). Cairo reads
# the PNGs back.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FIGURE_TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)

add_executable(figure_test ../figure_test.cpp ${PROJECT_SOURCE_DIR}/app/plot_command.cpp
  ${PROJECT_SOURCE_DIR}/app/cli_support.cpp)
target_link_libraries(figure_test PRIVATE micro3d_report PkgConfig::FIGURE_TEST_CAIRO CLI11::CLI11
  micro3d_test_support GTest::gtest_main)
# Beside the other test programs, where scripts and people look for it.
set_target_properties(figure_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
gtest_discover_tests(figure_test DISCOVERY_TIMEOUT 60)
