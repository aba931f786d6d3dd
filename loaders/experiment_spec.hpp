#pragma once
// An evolution experiment (configs/experiments/*.yaml): which side evolves,
// on which scenarios, against which fixed controller, with which GA settings.
#include <cstdint>
#include <string>
#include <vector>

#include "base/enum_names.hpp"

namespace micro3d {

// How the runs place the units of their scenarios (docs/EVOLUTION.md): once
// from the run's seed, afresh every generation, or once from the
// experiment's placement_seed, the same maps for every run.
enum class Placements { kOnce, kEveryGeneration, kShared };
const char* placements_name(Placements p);  // as in the YAML: once, every-generation, shared

struct FixedController {
  enum class Kind { kBaseline, kParams, kFront, kChromosome };
  Kind kind = Kind::kBaseline;
  std::string path;    // params file or front file (resolved against the experiment file)
  std::string member;  // front member: an id, "most-damage-done" or "most-survival"
  std::string bits;    // chromosome
  std::string label;   // in words, for videos ("member 51 of vultures-seed-01"); optional
};

struct ExperimentSpec {
  std::string file;
  std::string name;
  std::string description;
  int evolving_side = 0;  // 0 player, 1 opponent
  std::vector<std::string> scenarios;
  FixedController fixed;
  Placements placements = Placements::kOnce;
  std::uint64_t placement_seed = 0;  // kShared only
  int tick_limit = 0;                // 0: world.yaml's
  int population = 0;
  int generations = 0;
  double crossover_probability = 0;
  double mutation_probability = 0;
};

ExperimentSpec load_experiment(const std::string& path);

// The opponent chain of `micro3d experiment paper` (docs/EXPERIMENT.md):
// which controller each stage's runs play against.
//   baseline: the ten vulture runs against the baseline zealots, the zealot
//             run against P_last's member with the most damage done.
//   paper:    one vulture run (seed 1) against the baseline zealots, the
//             zealot run against that run's front member with the most damage
//             done, then the ten vulture runs against the zealot run's front
//             member with the most damage done (the paper's "manual
//             co-evolution").
enum class OpponentChain { kBaseline, kPaper };
inline constexpr EnumNames<OpponentChain, 2> kOpponentChainNames{
    {{OpponentChain::kBaseline, "baseline"}, {OpponentChain::kPaper, "paper"}}};
const char* chain_name(OpponentChain c);  // baseline, paper
// InputError "WHAT 'NAME': expected baseline or paper" for anything else.
OpponentChain parse_chain(const std::string& name, const std::string& what);

// One scale of `micro3d experiment paper`.
struct PaperScale {
  std::string name;
  std::string experiment_file;  // the vultures' experiment (resolved against the settings file)
  OpponentChain chain = OpponentChain::kBaseline;  // the default of --chain
  int seeds = 0;                                   // vulture runs 1..seeds
  int random_chromosomes = 0;
  int random_scenarios = 0;
  int plot_every = 5;  // generations between the fronts of a front-evolution figure
};

// configs/experiments/paper.yaml: the seed of the experiment's own
// statistics (random chromosomes, random scenarios) and its scales.
struct PaperSettings {
  std::string file;
  std::uint64_t statistics_seed = 0;
  std::vector<PaperScale> scales;  // in file order
};

PaperSettings load_paper_settings(const std::string& path);
// The scale called `name`; InputError "--scale 'NAME': FILE has a, b" otherwise.
const PaperScale& find_paper_scale(const PaperSettings& settings, const std::string& name);

}  // namespace micro3d
