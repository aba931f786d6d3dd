# Figures of the paper's experiments (cairo) and the run and experiment
# files they are made from. Reads runs with the run directory's reader
# (rundir/, on the generic engine and base): links neither micro/ nor sim.
find_package(PkgConfig REQUIRED)
pkg_check_modules(REPORT_CAIRO REQUIRED IMPORTED_TARGET cairo)

find_package(nlohmann_json 3 REQUIRED)

add_library(micro3d_report STATIC cairo_support.cpp coevolution_figures.cpp experiment_figures.cpp
  figure.cpp front_files.cpp matrix_figure.cpp objective_stats.cpp paper_claims.cpp factorial_effects.cpp effects_figure.cpp
  gallery_assets.cpp gallery_html.cpp gallery_svg.cpp html_text.cpp sweep_page.cpp)
target_include_directories(micro3d_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_report PUBLIC micro3d_base nlohmann_json::nlohmann_json
  PRIVATE micro3d_rundir PkgConfig::REPORT_CAIRO)
