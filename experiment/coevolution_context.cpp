#include "experiment/coevolution_context.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>

#include "base/input_error.hpp"
#include "experiment/stage_evolution.hpp"
#include "micro/coevolution_setup.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/run_yaml.hpp"

namespace micro3d {

namespace fs = std::filesystem;

void CoevolutionContext::say(const std::string& line) const {
  if (!o.quiet) std::fprintf(stderr, "experiment: %s\n", line.c_str());
}

fs::path CoevolutionContext::coevolution_run(int seed) const {
  return out / "runs" / run_name("coevolution", seed);
}
fs::path CoevolutionContext::mixed_run() const {
  return out / "runs" / run_name("mixed", 1);
}
fs::path CoevolutionContext::vulture_run() const {
  return out / "runs" / run_name("vultures", 1);
}
fs::path CoevolutionContext::zealot_run() const {
  return out / "runs" / run_name("zealots", 1);
}
fs::path CoevolutionContext::mixed_reference_run() const {
  return out / "runs" / run_name("mixed-reference", 1);
}
fs::path CoevolutionContext::zealots_experiment() const {
  return out / "experiments" / "zealots.yaml";
}

CoevolutionResult read_coevolution_result(const CoevolutionContext& c, const fs::path& dir) {
  const std::string run_file = (dir / "run.yaml").string();
  const StoredRun stored = read_stored_run(run_file, kCoevolutionBlocks);
  CoevolutionResult r;
  r.dir = dir;
  r.spec = load_coevolution(stored.experiment_file);
  r.seed = stored.seed;
  const MicroGameSpec game_spec = make_game_spec(c.sim, r.spec, stored.seed, c.threads);
  require_same_run_config(dir.string(), stored, coevolution_config_yaml(c.sim, r.spec, game_spec),
                          kCoevolutionBlocks, "its champions cannot be replayed faithfully");
  r.game = make_micro_game(c.sim, game_spec);
  r.stored = read_stored_coevolution(dir.string(), *r.game);
  if (r.stored.champions[0].empty() || r.stored.champions[1].empty())
    throw InputError(dir.string() + ": the run has no champions yet");
  return r;
}

double run_seconds(const fs::path& generations_csv) {
  std::ifstream in(generations_csv);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  const std::size_t comma = last.rfind(',');
  if (comma == std::string::npos) return -1;
  try {
    return std::stod(last.substr(comma + 1));
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace micro3d
