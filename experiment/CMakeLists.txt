# The paper's experiment as a library (`micro3d experiment paper`, `micro3d
# record`): its stages, the recording of front members, the report, and
# micro3d-render spawned as a separate program (never linked). Joins
# evolution, the recorder, the figures and the replay index.
find_package(nlohmann_json 3 REQUIRED)
add_library(micro3d_experiment STATIC
  coevolution_context.cpp
  coevolution_experiment.cpp
  coevolution_progress.cpp
  coevolution_report.cpp
  coevolution_robustness.cpp
  coevolution_runs.cpp
  coevolution_settings.cpp
  coevolution_videos.cpp
  evolution_stage.cpp
  experiment_identity.cpp
  figures_stage.cpp
  fronts_stage.cpp
  gallery_model.cpp
  gallery_stage.cpp
  gallery_videos.cpp
  member_recording.cpp
  mp4_size.cpp
  opponent_chain.cpp
  paper_experiment.cpp
  paper_replays.cpp
  paper_report.cpp
  paper_videos.cpp
  recordable_run.cpp
  renderer.cpp
  report_stage.cpp
  stage.cpp
  stage_experiment.cpp
  statistics_stage.cpp
  sweep_config.cpp
  sweep_design.cpp
  sweep_run.cpp
  sweep_tables.cpp
  video_choice.cpp)
target_include_directories(micro3d_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_experiment
  PUBLIC micro3d_evolve micro3d_recorder micro3d_replay_index micro3d_replays micro3d_loaders
         micro3d_sim
  PRIVATE micro3d_report micro3d_run_directory nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(micro3d_experiment PRIVATE MICRO3D_VERSION="${PROJECT_VERSION}"
  # The gallery's side colours are those micro3d-render draws with by default.
  MICRO3D_RENDER_STYLE="${MICRO3D_CONFIG_DIR}/render.yaml")
