#pragma once
// Deb's elitist NSGA-II (Deb, Pratap, Agarwal and Meyarivan 2002): parents
// and offspring compete, survivors are chosen front by front, the last front
// by crowding distance; parents are picked by binary crowded tournament and
// varied by the coding (nsga2/codings.hpp): two-point crossover and
// bit-flip mutation on bit strings (`Nsga2`), SBX and polynomial mutation on
// real vectors (`RealNsga2`). The engine is a template over the coding so
// that it works on any genome without knowing one; it only reads objective
// vectors. Works for any problem and any population size >= 2.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "base/rng.hpp"
#include "nsga2/codings.hpp"
#include "nsga2/individual.hpp"
#include "nsga2/problem.hpp"

namespace micro3d {

// Remembers objectives per (epoch, genome) so a genome is simulated once.
// Past `limit` distinct genomes it starts afresh, bounding memory in very
// long runs (results never depend on what the cache holds).
template <class G>
class BasicEvaluationCache {
 public:
  static constexpr std::size_t kDefaultLimit = 4'000'000;  // about 0.5 GB of bit strings
  explicit BasicEvaluationCache(std::size_t limit = kDefaultLimit) : limit_(limit) {}

  // Evaluates what is not cached (each distinct genome once) and fills `out`.
  void evaluate(BasicProblem<G>& problem, const std::vector<G>& genomes, int generation,
                std::vector<double>& out);
  std::uint64_t hits() const { return hits_; }
  std::uint64_t misses() const { return misses_; }

 private:
  std::size_t limit_;
  std::uint64_t epoch_ = 0;
  std::unordered_map<std::string, std::size_t> known_;  // genome's bytes -> slot
  std::vector<double> values_;                          // objectives, slot by slot
  std::uint64_t hits_ = 0, misses_ = 0;
};
using EvaluationCache = BasicEvaluationCache<Genome>;

template <class Coding>
class Nsga2Engine {
 public:
  using ProblemType = typename Coding::problem_type;
  using GenomeType = typename Coding::genome_type;
  using Settings = typename Coding::settings_type;
  using IndividualType = BasicIndividual<GenomeType>;

  // Everything needed to continue a run exactly where it stood.
  struct Snapshot {
    int generation = -1;
    std::uint64_t next_id = 0;
    std::uint64_t evaluations = 0;
    Rng::State rng{};
    std::vector<IndividualType> population;
  };

  Nsga2Engine(ProblemType& problem, const Settings& settings, std::uint64_t seed);
  Nsga2Engine(ProblemType& problem, const Settings& settings, const Snapshot& snapshot);

  // Generation 0: a random population, evaluated and ranked.
  void initialize();
  // One generation: offspring, evaluation, survival.
  void advance();

  // The same steps one by one, for callers that evaluate genomes themselves
  // (co-evolution, nsga2/coevolution.hpp, scores them by games against the
  // other population): initialize() is adopt_initial(random_population())
  // with an evaluation between; advance() is breed(), an evaluation and
  // survive(parents and offspring). Each draws from the engine's generator
  // exactly as the whole steps do.
  //
  // Generation 0's genomes with fresh ids, not evaluated.
  std::vector<IndividualType> random_population();
  // Makes `evaluated` (objectives set) generation 0: ranked and crowded,
  // counted as evaluated.size() evaluations.
  void adopt_initial(std::vector<IndividualType> evaluated);
  // The next generation's offspring, bred from the population's current
  // ranks and crowding, with fresh ids, not evaluated.
  std::vector<IndividualType> breed();
  // The next generation: survival among `evaluated` (objectives set; for
  // co-evolution the parents re-scored and the offspring), which counts as
  // evaluated.size() evaluations.
  void survive_generation(std::vector<IndividualType> evaluated);

  int generation() const { return generation_; }
  const std::vector<IndividualType>& population() const { return population_; }
  std::uint64_t evaluations() const { return evaluations_; }  // genomes scored, cached or not
  const BasicEvaluationCache<GenomeType>& cache() const { return cache_; }
  const Coding& coding() const { return coding_; }
  Snapshot snapshot() const;

  // The population's first front, in population order.
  std::vector<IndividualType> first_front() const;

 private:
  void evaluate(std::vector<IndividualType>& individuals);
  std::vector<IndividualType> offspring();
  void survive(std::vector<IndividualType> all);

  ProblemType& problem_;
  Settings settings_;
  Coding coding_;
  Rng rng_;
  int generation_ = -1;
  std::uint64_t next_id_ = 0;
  std::uint64_t evaluations_ = 0;
  std::vector<IndividualType> population_;
  BasicEvaluationCache<GenomeType> cache_;
};

// Defined (explicitly instantiated) in nsga2.cpp for the codings of
// codings.hpp.
using Nsga2 = Nsga2Engine<BinaryCoding>;
using RealNsga2 = Nsga2Engine<RealCoding>;

}  // namespace micro3d
