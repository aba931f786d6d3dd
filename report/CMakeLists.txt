# Figures of the paper's experiments (cairo) and the run files they are made
# from. Reads runs as plain CSV: links neither evolve nor sim (only the
# header-only sim/input_error.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(REPORT_CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(micro3d_report STATIC figure.cpp front_files.cpp)
target_include_directories(micro3d_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_report PRIVATE PkgConfig::REPORT_CAIRO)
