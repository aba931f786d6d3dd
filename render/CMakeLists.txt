# micro3d-render: replays into videos, with no display. Reads replays only:
# links micro3d_replays and never sim, loaders or evolve.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(LIBAVFILTER REQUIRED IMPORTED_TARGET libavfilter)

# Frame sinks: MP4, WebM, WebP, GIF (libavcodec; GIF's palette by libavfilter's
# palettegen and paletteuse), PNG (cairo), raw; the encoding thread.
add_library(micro3d_render_output STATIC gif_sink.cpp libav_encoder.cpp
  png_sinks.cpp raw_sink.cpp threaded_sink.cpp video_concat.cpp video_format.cpp video_sinks.cpp)
target_include_directories(micro3d_render_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_render_output PUBLIC micro3d_base PkgConfig::CAIRO Threads::Threads
                      PRIVATE PkgConfig::LIBAV PkgConfig::LIBAVFILTER)

# The 2D layer (cairo): HUD, tile labels, cards, and the text fitting they share.
add_library(micro3d_render_hud STATIC hud.cpp text_fit.cpp)
target_include_directories(micro3d_render_hud PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_render_hud PUBLIC PkgConfig::CAIRO)

# The 3D scene (OpenGL 3.3 core through OSMesa or EGL), playback, cameras,
# the style file (base's strict YAML reader) and the jobs; and the executable.
add_library(micro3d_render STATIC camera.cpp camera_log.cpp camera_path.cpp compositor.cpp director.cpp
  ghost_overlay.cpp gl_context.cpp heap_tuning.cpp jobs.cpp
  meshes.cpp overlay.cpp overview.cpp paths.cpp playback.cpp progress.cpp scene_renderer.cpp style.cpp wide_lines.cpp)
target_include_directories(micro3d_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_render PUBLIC micro3d_replays micro3d_render_hud micro3d_render_output
  Eigen3::Eigen PkgConfig::CAIRO PRIVATE PkgConfig::EGL micro3d_base_yaml micro3d_replay_index
  ${CMAKE_DL_LIBS})
# OSMesa's header only: the library is opened at run time (gl_context.cpp).
target_include_directories(micro3d_render PRIVATE ${OSMESA_INCLUDE_DIRS})

add_executable(micro3d-render main.cpp)
target_link_libraries(micro3d-render PRIVATE micro3d_render CLI11::CLI11)
target_compile_definitions(micro3d-render PRIVATE MICRO3D_VERSION="${PROJECT_VERSION}"
  MICRO3D_RENDER_STYLE="${MICRO3D_CONFIG_DIR}/render.yaml")
