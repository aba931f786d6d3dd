#pragma once
// DIR/experiment.json: what an experiment directory was started as, the
// experiment, its scale and (the paper's) opponent chain. Its runs and
// generated files belong to those: continuing it with another scale or
// chain would resume checkpoints of one experiment under the settings of
// another and mix the two in one report. So every run of `micro3d
// experiment` checks what it is asked for against the file first, and the
// gallery reads from it the command that re-runs the experiment.
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "base/enum_names.hpp"
#include "loaders/experiment_spec.hpp"

namespace micro3d {

enum class ExperimentKind { kPaper, kCoevolution };
inline constexpr EnumNames<ExperimentKind, 2> kExperimentKindNames{
    {{ExperimentKind::kPaper, "paper"}, {ExperimentKind::kCoevolution, "coevolution"}}};

struct ExperimentIdentity {
  ExperimentKind kind = ExperimentKind::kPaper;
  std::string scale;                   // a scale of the experiment's configuration file
  std::optional<OpponentChain> chain;  // the paper's opponent chain; none for co-evolution
};

// What DIR/experiment.json records; nullopt when there is none and nothing
// was run there. A directory from before the file is read from what it
// holds, its scale empty (unknown): runs/coevolution-seed-01, the
// co-evolution experiment; chain.json, the paper experiment with that chain;
// other runs and no chain file, the paper experiment with the baseline
// chain, the only one there was. Throws InputError for a file it cannot read.
std::optional<ExperimentIdentity> read_experiment_identity(const std::filesystem::path& dir);

// What a directory's configuration was: a digest (loaders/config_files.hpp)
// of every file the experiment reads: the simulator's four, the render
// style, the experiment's settings and the experiment files of its scale.
// Files it does not read (other experiments, controllers) are not part of
// it, so editing them leaves the directory alone.
struct ConfigRecord {
  std::string dir;                           // the configuration directory (for messages)
  std::map<std::string, std::string> files;  // path (relative to dir when inside it) -> digest
};
// `files`: the experiment's own files, absolute or relative to config_dir;
// the simulator's files and render.yaml are added. A file that cannot be
// read is recorded as absent.
ConfigRecord config_record(const std::string& config_dir, const std::vector<std::string>& files);

// What to do when a directory's configuration changed since it was made.
enum class ConfigChange {
  kRefuse,  // one line naming the file, exit 2 (the default)
  kRedo,    // remove the stages' outputs that read the changed files, then go on
};

// Creates DIR and records `id` and `config` in DIR/experiment.json, after
// checking that a directory already started was started as the same
// experiment (a directory from before the file is taken at its recorded
// chain and any scale) and with the same configuration (a directory from
// before the configuration was recorded takes this one). Throws InputError
// naming what differs and the options that continue it. With kRedo, a
// changed configuration removes what depends on it: everything but
// experiment.json, or only videos/ and gallery/ when render.yaml alone
// changed; `say` reports what was removed.
void settle_experiment_identity(const std::filesystem::path& dir, const ExperimentIdentity& id,
                                const ConfigRecord& config, ConfigChange change,
                                const std::function<void(const std::string&)>& say);

// The words of `micro3d experiment` that name `id`, the directory aside:
// {"paper", "--scale", "quick", "--chain", "baseline"}.
std::vector<std::string> experiment_arguments(const ExperimentIdentity& id);

}  // namespace micro3d
