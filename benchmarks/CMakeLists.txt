find_package(benchmark REQUIRED)

# A benchmark program of one source file, NAME.cpp, linked to the libraries
# given, and told where configs/ is.
function(micro3d_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE MICRO3D_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")
endfunction()

micro3d_benchmark(sim_benchmark micro3d_loaders micro3d_sim benchmark::benchmark)
# Issue 19's next layout, measured first: skirmishes in the lanes, one kernel.
micro3d_benchmark(lanes_prototype_benchmark micro3d_sim benchmark::benchmark)
micro3d_benchmark(nsga2_benchmark micro3d_micro benchmark::benchmark)
micro3d_benchmark(replay_benchmark micro3d_recorder benchmark::benchmark)
micro3d_benchmark(render_benchmark micro3d_render micro3d_recorder benchmark::benchmark)

# Not a Google Benchmark: ZDT fronts of our codings beside pagmo2's (docs/EVOLUTION.md).
add_executable(zdt_comparison zdt_comparison.cpp)
target_link_libraries(zdt_comparison PRIVATE micro3d_nsga2)

# Issue 15's rendering goals: render only, encode only (ffmpeg) and end to
# end on two clips at presets medium and veryfast, in one interleaved run.
micro3d_benchmark(render_speed_benchmark micro3d_render micro3d_recorder benchmark::benchmark)

# GIF by libavfilter's palettegen/paletteuse with each dither (issue 18): size,
# PSNR against the source frames, time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GIF_BENCH_LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
micro3d_benchmark(gif_benchmark micro3d_render micro3d_recorder PkgConfig::GIF_BENCH_LIBAV
                  benchmark::benchmark)

# Master/worker evaluation: plainly, or under mpirun (docs/PERFORMANCE.md, "Cluster").
micro3d_benchmark(cluster_benchmark micro3d_cluster_session benchmark::benchmark)

# Not a Google Benchmark: the scaling model of docs/PERFORMANCE.md, "Cluster".
micro3d_benchmark(cluster_model micro3d_cluster CLI11::CLI11)
