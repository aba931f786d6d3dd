#include "app/record_command.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/cli_support.hpp"
#include "experiment/recording_member.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

struct RecordOptions {
  std::string run, out, config_dir;
  std::vector<std::string> members{"extremes", "knee"};
  std::string scenarios = "training";
  bool quiet = false;
};

int run_record(const RecordOptions& opt) {
  const RecordableRun run = load_recordable_run(opt.run, opt.config_dir);
  MemberRecording r =
      recording_of(run, run.front, opt.members, opt.scenarios, opt.run,
                   opt.out.empty() ? (fs::path(opt.run) / "replays").string() : opt.out);
  if (!opt.quiet)
    r.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  const RecordingResult result = record_members(r);
  if (!opt.quiet)
    std::fprintf(stderr, "micro3d: %d replays and index.json in %s\n",
                 static_cast<int>(result.index.replays.size()), r.out.c_str());
  return kExitOk;
}

}  // namespace

void register_record_command(CLI::App& parent) {
  auto opt = std::make_shared<RecordOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "record", "Record replays of chosen members of an evolution run's front, with an index");
  cmd->add_option("--run", opt->run, "Run directory (written by micro3d evolve)")->required();
  cmd->add_option("--members", opt->members,
                  "Which members: extremes, knee, all and/or member ids (default: extremes knee)");
  cmd->add_option("--scenarios", opt->scenarios,
                  "training (the run's scenarios and placements of its last generation) or "
                  "random:N (N placements of the 'random' scenario)")
      ->capture_default_str();
  cmd->add_option("--out", opt->out,
                  "Directory for the replays and index.json (default: RUN/replays)");
  cmd->add_flag("--quiet", opt->quiet, "No progress on stderr");
  cmd->add_option("--config-dir", opt->config_dir,
                  "configs/ to use instead of the run's own (must be identical to it)");
  cmd->callback([opt] { run_record(*opt); });
}

}  // namespace micro3d
