# The replay format: depends on base and the standard library only (no sim,
# no evolve), so that the renderer can read replays and nothing else.
add_library(micro3d_replays STATIC
  behaviour.cpp
  behaviour_summary.cpp
  byte_io.cpp
  frame_codec.cpp
  member_replay.cpp
  member_role.cpp
  quantisation.cpp
  replay.cpp
  replay_format.cpp
  replay_reader.cpp
  replay_writer.cpp)
target_include_directories(micro3d_replays PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_replays PUBLIC micro3d_base)

# index.json, the list of replays the recorder and the experiment write and
# the reel reads: one writer and one reader, with the JSON library.
find_package(nlohmann_json 3 REQUIRED)
add_library(micro3d_replay_index STATIC replay_index.cpp)
target_link_libraries(micro3d_replay_index PUBLIC micro3d_base PRIVATE nlohmann_json::nlohmann_json)
