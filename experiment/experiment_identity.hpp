#pragma once
// DIR/experiment.json: what an experiment directory was started as, the
// experiment, its scale and (the paper's) opponent chain. Its runs and
// generated files belong to those: continuing it with another scale or
// chain would resume checkpoints of one experiment under the settings of
// another and mix the two in one report. So every run of `micro3d
// experiment` checks what it is asked for against the file first, and the
// gallery reads from it the command that re-runs the experiment.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "base/enum_names.hpp"

namespace micro3d {

enum class ExperimentKind { kPaper, kCoevolution };
inline constexpr EnumNames<ExperimentKind, 2> kExperimentKindNames{
    {{ExperimentKind::kPaper, "paper"}, {ExperimentKind::kCoevolution, "coevolution"}}};

struct ExperimentIdentity {
  ExperimentKind kind = ExperimentKind::kPaper;
  std::string scale;  // a scale of the experiment's configuration file
  std::string chain;  // the paper's opponent chain (baseline, paper); empty for co-evolution
};

// What DIR/experiment.json records; nullopt when there is none and nothing
// was run there. A directory from before the file is read from what it
// holds, its scale empty (unknown): runs/coevolution-seed-01, the
// co-evolution experiment; chain.json, the paper experiment with that chain;
// other runs and no chain file, the paper experiment with the baseline
// chain, the only one there was. Throws InputError for a file it cannot read.
std::optional<ExperimentIdentity> read_experiment_identity(const std::filesystem::path& dir);

// Creates DIR and records `id` in DIR/experiment.json, after checking that
// a directory already started was started as the same experiment (a
// directory from before the file is taken at its recorded chain and any
// scale). Throws InputError naming what differs and the options that
// continue it.
void settle_experiment_identity(const std::filesystem::path& dir, const ExperimentIdentity& id);

// The words of `micro3d experiment` that name `id`, the directory aside:
// {"paper", "--scale", "quick", "--chain", "baseline"}.
std::vector<std::string> experiment_arguments(const ExperimentIdentity& id);

}  // namespace micro3d
