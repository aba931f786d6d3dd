# The pipelines as a library (`micro3d experiment`, `record`, `gallery`,
# `sweep`), files named by what they belong to: stage_* (the stage machinery
# every experiment shares: a stage's inputs and outputs, evolution runs,
# fronts), paper_* and coevolution_* (each experiment's own stages),
# recording_* (replays of front members), video_* (micro3d-render, spawned
# as a separate program and never linked), gallery_* and sweep_*; and
# experiment_identity (what an experiment directory was made from).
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
  experiment_identity.cpp
  gallery_reader.cpp
  gallery_stage.cpp
  gallery_videos.cpp
  paper_experiment.cpp
  paper_figures_stage.cpp
  paper_opponent_chain.cpp
  paper_replays.cpp
  paper_report.cpp
  paper_report_stage.cpp
  paper_statistics_stage.cpp
  paper_videos.cpp
  recording_member.cpp
  recording_run.cpp
  stage.cpp
  stage_counting.cpp
  stage_evolution.cpp
  stage_experiment.cpp
  stage_fronts.cpp
  stage_log.cpp
  score_checkpoint.cpp
  sweep_config.cpp
  sweep_design.cpp
  sweep_run.cpp
  sweep_tables.cpp
  video_choice.cpp
  video_mp4_size.cpp
  video_renderer.cpp)
target_include_directories(micro3d_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(micro3d_experiment
  PUBLIC micro3d_micro micro3d_recorder micro3d_replay_index micro3d_replays micro3d_loaders
         micro3d_sim
  PRIVATE micro3d_report micro3d_rundir nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(micro3d_experiment PRIVATE MICRO3D_VERSION="${PROJECT_VERSION}"
  # The gallery's side colours are those micro3d-render draws with by default.
  MICRO3D_RENDER_STYLE="${MICRO3D_CONFIG_DIR}/render.yaml")
