# Tests of micro3d-render. video_probe decodes produced files with libavformat.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV_TEST REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
add_library(micro3d_video_probe STATIC video_probe.cpp)
# The hand-built two-unit replay the renderer's tests draw.
add_library(micro3d_two_unit_replay STATIC two_unit_replay.cpp)
target_include_directories(micro3d_two_unit_replay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_two_unit_replay PUBLIC micro3d_replays Eigen3::Eigen)
target_include_directories(micro3d_video_probe PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_video_probe PUBLIC PkgConfig::LIBAV_TEST)

add_executable(frame_sink_test frame_sink_test.cpp)
target_link_libraries(frame_sink_test PRIVATE micro3d_render_output micro3d_video_probe GTest::gtest_main)
gtest_discover_tests(frame_sink_test DISCOVERY_TIMEOUT 60)

add_executable(hud_test hud_test.cpp)
target_link_libraries(hud_test PRIVATE micro3d_render_hud micro3d_render_output GTest::gtest_main)
gtest_discover_tests(hud_test DISCOVERY_TIMEOUT 60)

add_executable(camera_test camera_test.cpp)
target_link_libraries(camera_test PRIVATE micro3d_render micro3d_two_unit_replay GTest::gtest_main)
gtest_discover_tests(camera_test DISCOVERY_TIMEOUT 60)

add_executable(render_test render_test.cpp)
target_link_libraries(render_test PRIVATE micro3d_render micro3d_replay_index micro3d_video_probe
                      micro3d_two_unit_replay
                      micro3d_test_support GTest::gtest_main)
target_compile_definitions(render_test PRIVATE MICRO3D_RENDER_BINARY="$<TARGET_FILE:micro3d-render>")
# micro3d records the mixed skirmish of the end-to-end mixed-sides test.
add_dependencies(render_test micro3d-render micro3d)
gtest_discover_tests(render_test DISCOVERY_TIMEOUT 60)

# The web formats (issue 15): WebM, GIF and animated WebP read back
# (webp_probe reads WebP by its chunks, FFmpeg 5.1 decoding only stills),
# and GIF's palette and dither on their own.
add_library(micro3d_sink_test_frames STATIC synthetic_frame.cpp webp_probe.cpp)
target_include_directories(micro3d_sink_test_frames PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_sink_test_frames PUBLIC PkgConfig::LIBAV_TEST)
target_link_libraries(frame_sink_test PRIVATE micro3d_sink_test_frames)
add_executable(web_formats_test web_formats_test.cpp)
target_link_libraries(web_formats_test PRIVATE micro3d_render_output micro3d_video_probe
                      micro3d_sink_test_frames GTest::gtest_main)
gtest_discover_tests(web_formats_test DISCOVERY_TIMEOUT 60)
# micro3d-render's formats end to end, and played in headless Chromium.
add_executable(render_web_formats_test render_web_formats_test.cpp)
target_link_libraries(render_web_formats_test PRIVATE micro3d_render micro3d_video_probe
  micro3d_two_unit_replay
  micro3d_sink_test_frames micro3d_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(render_web_formats_test PRIVATE
  MICRO3D_RENDER_BINARY="$<TARGET_FILE:micro3d-render>")
add_dependencies(render_web_formats_test micro3d-render)
gtest_discover_tests(render_web_formats_test DISCOVERY_TIMEOUT 60)
# Antialiasing without multisampling: lines and silhouettes (wide_lines.hpp).
add_executable(antialias_test antialias_test.cpp)
target_link_libraries(antialias_test PRIVATE micro3d_render GTest::gtest_main)
target_compile_definitions(antialias_test PRIVATE MICRO3D_TEST_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")
gtest_discover_tests(antialias_test DISCOVERY_TIMEOUT 60)
# The director camera (issue 25) on constructed skirmishes and the kiting
# maps, measured with the camera log; micro3d records the maps.
add_executable(render_director_test render_director_test.cpp)
target_link_libraries(render_director_test PRIVATE micro3d_render micro3d_test_support
                      GTest::gtest_main)
target_compile_definitions(render_director_test PRIVATE
  MICRO3D_RENDER_BINARY="$<TARGET_FILE:micro3d-render>" MICRO3D_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")
add_dependencies(render_director_test micro3d-render micro3d)
gtest_discover_tests(render_director_test DISCOVERY_TIMEOUT 60)
# micro3d-render paths (issue 25): trajectories as a figure.
add_executable(render_paths_test render_paths_test.cpp)
target_link_libraries(render_paths_test PRIVATE micro3d_render micro3d_test_support
                      GTest::gtest_main)
target_compile_definitions(render_paths_test PRIVATE
  MICRO3D_RENDER_BINARY="$<TARGET_FILE:micro3d-render>" MICRO3D_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")
add_dependencies(render_paths_test micro3d-render)
gtest_discover_tests(render_paths_test DISCOVERY_TIMEOUT 60)
# What Playback gives the HUD: the member's role in words.
add_executable(playback_hud_test playback_hud_test.cpp)
target_link_libraries(playback_hud_test PRIVATE micro3d_render micro3d_two_unit_replay
                      GTest::gtest_main)
target_compile_definitions(playback_hud_test PRIVATE MICRO3D_TEST_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")
gtest_discover_tests(playback_hud_test DISCOVERY_TIMEOUT 60)
# compare --overlay: the ghost comparison (issue 25).
add_executable(ghost_overlay_test ghost_overlay_test.cpp)
target_link_libraries(ghost_overlay_test PRIVATE micro3d_render micro3d_two_unit_replay
                      micro3d_test_support GTest::gtest_main)
target_compile_definitions(ghost_overlay_test PRIVATE
  MICRO3D_RENDER_BINARY="$<TARGET_FILE:micro3d-render>")
add_dependencies(ghost_overlay_test micro3d-render)
gtest_discover_tests(ghost_overlay_test DISCOVERY_TIMEOUT 60)

add_executable(scene_opaque_test scene_opaque_test.cpp)
target_link_libraries(scene_opaque_test PRIVATE micro3d_render GTest::gtest_main)
target_compile_definitions(scene_opaque_test PRIVATE MICRO3D_TEST_CONFIG_DIR="${MICRO3D_CONFIG_DIR}")
gtest_discover_tests(scene_opaque_test DISCOVERY_TIMEOUT 60)
