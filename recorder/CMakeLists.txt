# The recorder: the one place that joins the simulator (an observer) and the
# replay format (a writer), and its inverse, verification by re-simulation.
add_library(micro3d_recorder STATIC
  replay_recorder.cpp
  replay_verify.cpp
  skirmish_inputs.cpp
  state_frame.cpp)
target_link_libraries(micro3d_recorder PUBLIC micro3d_replays micro3d_sim micro3d_loaders)
target_compile_definitions(micro3d_recorder PRIVATE MICRO3D_VERSION="${PROJECT_VERSION}")
