#pragma once
// Turns an experiment file and the simulator configuration into a micro
// problem and the text of run.yaml's `config` block.
#include <string>
#include <vector>

#include "loaders/experiment_spec.hpp"
#include "loaders/sim_config.hpp"
#include "micro/micro_problem.hpp"
#include "nsga2/nsga2.hpp"
#include "sim/chromosome.hpp"

namespace micro3d {

// The member of `front` (read from `front_path`, named in messages) that
// `member` names: an id, "most-damage-done" or "most-survival" (ties: the
// other objective, then the lowest id). Throws InputError.
const Individual& front_member(const std::vector<Individual>& front, const std::string& front_path,
                               const std::string& member);
// Its controller, the front read from the file.
Genome front_member_genome(const std::string& front_path, const std::string& member);
// A 226-bit member decodes for every type; a longer one onto `composition`;
// genes read by `reading` (the experiment's world's chromosome_reading).
SideController front_member_controller(const std::string& front_path, const std::string& member,
                                       std::span<const int> composition,
                                       const ChromosomeReading& reading = {});

// The scenarios named in `names`, from the configuration; an unknown name
// throws InputError prefixed by `where` ("FILE: experiment.scenarios").
std::vector<ScenarioSpec> find_scenarios(const SimConfig& sim,
                                         const std::vector<std::string>& names,
                                         const std::string& where);

// The unit types `side` has in every one of `scenarios` (they must agree:
// a chromosome's blocks follow them, in evolution and co-evolution alike);
// throws InputError prefixed by `where`, naming the first scenario that
// differs and both compositions.
std::vector<int> evolving_composition(const std::vector<ScenarioSpec>& scenarios, int side,
                                      const UnitCatalog& catalog, const std::string& where);

// The length of the experiment's genomes: a 226-bit block per unit type of
// the evolving side.
int experiment_genome_bits(const SimConfig& sim, const ExperimentSpec& experiment);

MicroProblemSpec make_problem_spec(const SimConfig& sim, const ExperimentSpec& experiment,
                                   std::uint64_t seed, int threads);

// The problem that scores genomes as `micro3d experiment paper`'s statistics
// and `micro3d evaluate` do: with random_scenarios == 0, the experiment's
// training scenarios with the placements its runs score genomes on (`seed`
// standing for the run's seed when they are not shared); otherwise
// random_scenarios placements of the scenario called 'random', the k-th from
// stream 1000 + k of `seed` (as placements: once would place them).
MicroProblemSpec evaluation_problem_spec(const SimConfig& sim, const ExperimentSpec& experiment,
                                         int random_scenarios, std::uint64_t seed, int threads);

// The number of random scenarios an evaluation's scenario choice names:
// "training" is 0 (the experiment's own), "random:N" is N (1 to 999999);
// anything else throws InputError. `micro3d evaluate --scenarios` and the
// Python module's evaluate(scenarios=...) read it here alike.
int evaluation_scenario_count(const std::string& spec);

// Throws InputError unless every genome has `bits` bits (a block per unit
// type of the evolving side), naming `what` and the first one that differs.
void check_genome_lengths(const std::vector<Genome>& genomes, int bits, const std::string& what);

// Replaces the experiment's fixed controller by `opponent`: a parameter
// file (explicit parameters or `chromosome: BITS`) when `member` is empty,
// else member `member` of a front file or of a run directory's front.csv.
// An empty `opponent` leaves it as it is (`micro3d evaluate --opponent`).
void replace_fixed_controller(ExperimentSpec& experiment, const std::string& opponent,
                              const std::string& member);

// `count` random genomes of `bits` bits, every bit uniform: bit k of genome
// g is the top bit of the (bits g + k)-th draw of xoshiro256** seeded with
// derive_seed(seed, 1), the stream (and order) of a run's generation 0, so
// the first P genomes of seed S are the initial population of run seed S.
std::vector<Genome> random_genomes(int count, int bits, std::uint64_t seed);

// A digest (FNV-1a, hexadecimal) of the simulator's configuration files:
// a changed unit or scenario definition is a different experiment.
std::string config_digest(const SimConfig& sim);

// Everything that decides a run's results except the seed and the number of
// generations, as YAML: the experiment, the resolved fixed controller, the
// simulator configuration. Two runs may be joined by --resume only when
// these texts are equal.
std::string effective_config_yaml(const SimConfig& sim, const ExperimentSpec& experiment,
                                  const MicroProblemSpec& problem);

}  // namespace micro3d
