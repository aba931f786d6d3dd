find_package(benchmark REQUIRED)

add_executable(sim_benchmark sim_benchmark.cpp)
target_link_libraries(sim_benchmark PRIVATE micro3d_loaders micro3d_sim benchmark::benchmark)
target_compile_definitions(sim_benchmark PRIVATE MICRO3D_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")

add_executable(nsga2_benchmark nsga2_benchmark.cpp)
target_link_libraries(nsga2_benchmark PRIVATE micro3d_evolve benchmark::benchmark)
target_compile_definitions(nsga2_benchmark PRIVATE MICRO3D_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")

add_executable(replay_benchmark replay_benchmark.cpp)
target_link_libraries(replay_benchmark PRIVATE micro3d_recorder benchmark::benchmark)
target_compile_definitions(replay_benchmark PRIVATE MICRO3D_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")

add_executable(render_benchmark render_benchmark.cpp)
target_link_libraries(render_benchmark PRIVATE micro3d_render micro3d_recorder benchmark::benchmark)
target_compile_definitions(render_benchmark PRIVATE MICRO3D_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")

# Not a Google Benchmark: ZDT fronts of our codings beside pagmo2's (docs/EVOLUTION.md).
add_executable(zdt_comparison zdt_comparison.cpp)
target_link_libraries(zdt_comparison PRIVATE micro3d_nsga2)

# Issue 15's rendering goals: render only, encode only (ffmpeg) and end to
# end on two clips at presets medium and veryfast, in one interleaved run.
add_executable(render_speed_benchmark render_speed_benchmark.cpp)
target_link_libraries(render_speed_benchmark PRIVATE micro3d_render micro3d_recorder
                      benchmark::benchmark)
target_compile_definitions(render_speed_benchmark PRIVATE MICRO3D_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")

# Master/worker evaluation: plainly, or under mpirun (docs/PERFORMANCE.md, "Cluster").
add_executable(cluster_benchmark cluster_benchmark.cpp)
target_link_libraries(cluster_benchmark PRIVATE micro3d_cluster_session benchmark::benchmark)
target_compile_definitions(cluster_benchmark PRIVATE MICRO3D_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")

# Not a Google Benchmark: the scaling model of docs/PERFORMANCE.md, "Cluster".
add_executable(cluster_model cluster_model.cpp)
target_link_libraries(cluster_model PRIVATE micro3d_cluster CLI11::CLI11)
target_compile_definitions(cluster_model PRIVATE MICRO3D_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")
