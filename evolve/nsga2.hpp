#pragma once
// Deb's elitist NSGA-II (Deb, Pratap, Agarwal and Meyarivan 2002) over bit
// strings: parents and offspring compete, survivors are chosen front by
// front, the last front by crowding distance; parents are picked by binary
// crowded tournament and varied by two-point crossover and bit-flip
// mutation. Works for any problem and any population size >= 2.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "evolve/problem.hpp"
#include "sim/rng.hpp"

namespace micro3d {

struct Nsga2Settings {
  int population = 50;
  double crossover_probability = 0.9;
  double mutation_probability = 0.05;  // per bit
  bool cache = true;                   // never evaluate a genome twice (deterministic problems)
};

struct Individual {
  std::uint64_t id = 0;  // unique within a run, in order of creation
  Genome genome;
  std::vector<double> objectives;
  int rank = 0;         // front index in the population, 0 = non-dominated
  double crowding = 0;  // crowding distance within its front
};

// Remembers objectives per (epoch, genome) so a genome is simulated once.
// Past `limit` distinct genomes it starts afresh, bounding memory in very
// long runs (results never depend on what the cache holds).
class EvaluationCache {
 public:
  static constexpr std::size_t kDefaultLimit = 4'000'000;  // about 0.5 GB
  explicit EvaluationCache(std::size_t limit = kDefaultLimit) : limit_(limit) {}

  // Evaluates what is not cached (each distinct genome once) and fills `out`.
  void evaluate(Problem& problem, const std::vector<Genome>& genomes, int generation,
                std::vector<double>& out);
  std::uint64_t hits() const { return hits_; }
  std::uint64_t misses() const { return misses_; }

 private:
  std::size_t limit_;
  std::uint64_t epoch_ = 0;
  std::unordered_map<std::string, std::size_t> known_;  // packed genome -> slot
  std::vector<double> values_;                          // objectives, slot by slot
  std::uint64_t hits_ = 0, misses_ = 0;
};

class Nsga2 {
 public:
  // Everything needed to continue a run exactly where it stood.
  struct Snapshot {
    int generation = -1;
    std::uint64_t next_id = 0;
    std::uint64_t evaluations = 0;
    Rng::State rng{};
    std::vector<Individual> population;
  };

  Nsga2(Problem& problem, const Nsga2Settings& settings, std::uint64_t seed);
  Nsga2(Problem& problem, const Nsga2Settings& settings, const Snapshot& snapshot);

  // Generation 0: a random population, evaluated and ranked.
  void initialize();
  // One generation: offspring, evaluation, survival.
  void advance();

  int generation() const { return generation_; }
  const std::vector<Individual>& population() const { return population_; }
  std::uint64_t evaluations() const { return evaluations_; }  // genomes scored, cached or not
  const EvaluationCache& cache() const { return cache_; }
  Snapshot snapshot() const;

  // The population's first front, in population order.
  std::vector<Individual> first_front() const;

 private:
  void evaluate(std::vector<Individual>& individuals);
  static void rank_and_crowd(std::vector<Individual>& individuals, int m);

  Problem& problem_;
  Nsga2Settings settings_;
  Rng rng_;
  int generation_ = -1;
  std::uint64_t next_id_ = 0;
  std::uint64_t evaluations_ = 0;
  std::vector<Individual> population_;
  EvaluationCache cache_;
};

}  // namespace micro3d
