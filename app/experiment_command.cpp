#include "app/experiment_command.hpp"

#include <memory>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "experiment/coevolution_experiment.hpp"
#include "experiment/paper_experiment.hpp"
#include "experiment/video_renderer.hpp"
#include "loaders/experiment_spec.hpp"

namespace micro3d {

void register_experiment_command(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand(
      "experiment", "Run a whole experiment: the paper's, or the co-evolution of issue 13");
  cmd->require_subcommand(1);
  auto opt = std::make_shared<PaperExperimentOptions>();
  CLI::App* paper = cmd->add_subcommand(
      "paper",
      "Ten vulture runs and a zealot run, in the order of the opponent chain; the unions and "
      "non-dominated sets of the vulture runs' fronts, random chromosomes and the fronts on "
      "random scenarios; figures, the front members' replays and videos, and report.md. "
      "Resumable: run it again to continue");
  paper->add_option("--out", opt->out, "Experiment directory")->required();
  paper
      ->add_option("--scale", opt->scale,
                   "quick (minutes) or full (the paper's budget): the scales of "
                   "configs/experiments/paper.yaml")
      ->capture_default_str();
  paper
      ->add_option("--chain", opt->chain,
                   "The opponent chain (default: the scale's, configs/experiments/paper.yaml). "
                   "baseline: the ten vulture runs against the baseline zealots, the zealot run "
                   "against P_last's member with the most damage done. paper: one vulture run "
                   "(seed 1) against the baseline zealots, the zealot run against its front's "
                   "member with the most damage done, the ten vulture runs against the zealot "
                   "run's front member with the most damage done. A directory continues only "
                   "with the chain it was started with")
      ->check(CLI::IsMember(names_of(kOpponentChainNames)));
  paper->add_option("--threads", opt->threads, "Evaluation threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  paper->add_flag("--quiet", opt->quiet, "No progress on stderr");
  paper->add_flag("--redo-changed", opt->redo_changed,
                  "When a file of the configuration changed since the directory was made, "
                  "remove the stages' outputs that read it and run them again (without it, such "
                  "a directory is refused)");
  paper->add_option("--render", opt->render,
                    "The micro3d-render program for the videos (default: next to micro3d, or "
                    "../render/micro3d-render from it)");
  paper->add_flag("--no-videos", opt->no_videos,
                  "Record the front members' replays but render no videos");
  paper->add_option("--video-size", opt->video_size,
                    "Frame size of the videos, WxH (default: the render style's)");
  add_config_dir_option(*paper, opt->config_dir);
  paper->callback([opt] {
    // Checked before the long stages start.
    check_video_size(opt->video_size);
    if (!opt->no_videos) opt->render = find_renderer(opt->render);
    run_paper_experiment(*opt);
  });

  auto co = std::make_shared<CoevolutionExperimentOptions>();
  CLI::App* coevolution = cmd->add_subcommand(
      "coevolution",
      "Co-evolution runs (several seeds, and mixed sides) beside one-sided reference runs; "
      "their progress measures, a robustness table, an arms-race reel and a comparison of the "
      "final champions, and report.md (docs/COEVOLUTION.md). Resumable: run it again to "
      "continue");
  coevolution->add_option("--out", co->out, "Experiment directory")->required();
  coevolution
      ->add_option("--scale", co->scale,
                   "quick (minutes) or full: the scales of "
                   "configs/experiments/coevolution-experiment.yaml")
      ->capture_default_str();
  coevolution->add_option("--threads", co->threads, "Skirmish threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  coevolution->add_flag("--quiet", co->quiet, "No progress on stderr");
  coevolution->add_flag("--redo-changed", co->redo_changed,
                        "When a file of the configuration changed since the directory was made, "
                        "remove the stages' outputs that read it and run them again");
  coevolution->add_option("--render", co->render,
                          "The micro3d-render program for the videos (default: next to "
                          "micro3d, or ../render/micro3d-render from it)");
  coevolution->add_flag("--no-videos", co->no_videos, "Record the replays but render no videos");
  coevolution->add_option("--video-size", co->video_size,
                          "Frame size of the videos, WxH (default: the render style's)");
  add_config_dir_option(*coevolution, co->config_dir);
  coevolution->callback([co] {
    check_video_size(co->video_size);
    if (!co->no_videos) co->render = find_renderer(co->render);
    run_coevolution_experiment(*co);
  });
}

}  // namespace micro3d
