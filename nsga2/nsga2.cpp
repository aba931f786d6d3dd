#include "nsga2/nsga2.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "nsga2/pareto.hpp"
#include "nsga2/variation.hpp"

namespace micro3d {
namespace {

// A genome's bytes: equal keys, equal genomes (bit strings hold one byte a
// bit; real vectors their doubles' representations).
template <class G>
std::string key_of(const G& g) {
  return std::string(reinterpret_cast<const char*>(g.data()),
                     g.size() * sizeof(typename G::value_type));
}

template <class I>
std::vector<double> objective_rows(const std::vector<I>& v, int m) {
  std::vector<double> rows;
  rows.reserve(v.size() * m);
  for (const auto& ind : v) rows.insert(rows.end(), ind.objectives.begin(), ind.objectives.end());
  return rows;
}

// Members of each front, in input order.
std::vector<std::vector<int>> fronts_of(const std::vector<int>& rank) {
  std::vector<std::vector<int>> fronts;
  for (int i = 0; i < static_cast<int>(rank.size()); ++i) {
    if (rank[i] >= static_cast<int>(fronts.size())) fronts.resize(rank[i] + 1);
    fronts[rank[i]].push_back(i);
  }
  return fronts;
}

template <class I>
void rank_and_crowd(std::vector<I>& v, int m) {
  const std::vector<double> rows = objective_rows(v, m);
  const std::vector<int> rank = nondominated_ranks(rows, m);
  for (const auto& front : fronts_of(rank)) {
    const std::vector<double> crowd = crowding_distances(rows, m, front);
    for (std::size_t k = 0; k < front.size(); ++k) {
      v[front[k]].rank = rank[front[k]];
      v[front[k]].crowding = crowd[k];
    }
  }
}

}  // namespace

template <class G>
void BasicEvaluationCache<G>::evaluate(BasicProblem<G>& problem, const std::vector<G>& genomes,
                                       int generation, std::vector<double>& out) {
  const int m = problem.objective_count();
  const std::uint64_t epoch = problem.evaluation_epoch(generation);
  if (epoch != epoch_ || known_.size() + genomes.size() > limit_) {
    known_.clear(), values_.clear();
    epoch_ = epoch;
  }
  // Each genome's slot in values_; a new distinct genome gets the next one.
  std::vector<std::size_t> slot(genomes.size());
  std::vector<G> todo;
  const std::size_t first_new = values_.size() / m;
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    const auto [it, inserted] = known_.try_emplace(key_of(genomes[i]), first_new + todo.size());
    if (inserted) todo.push_back(genomes[i]);
    slot[i] = it->second;
  }
  hits_ += genomes.size() - todo.size();
  misses_ += todo.size();
  values_.resize((first_new + todo.size()) * m);
  if (!todo.empty()) {
    try {
      problem.evaluate(todo, generation, std::span<double>(values_).subspan(first_new * m));
    } catch (...) {
      // Forget the genomes of the failed batch.
      for (auto it = known_.begin(); it != known_.end();)
        it = it->second >= first_new ? known_.erase(it) : std::next(it);
      values_.resize(first_new * m);
      throw;
    }
  }
  out.resize(genomes.size() * m);
  for (std::size_t i = 0; i < genomes.size(); ++i)
    std::copy_n(values_.begin() + slot[i] * m, m, out.begin() + i * m);
}

template <class C>
Nsga2Engine<C>::Nsga2Engine(ProblemType& problem, const Settings& settings, std::uint64_t seed)
    : problem_(problem), settings_(settings), coding_(problem, settings), rng_(seed) {
  if (settings.population < 2)
    throw std::invalid_argument("NSGA-II needs a population of at least 2");
}

template <class C>
Nsga2Engine<C>::Nsga2Engine(ProblemType& problem, const Settings& settings, const Snapshot& s)
    : problem_(problem),
      settings_(settings),
      coding_(problem, settings),
      rng_(Rng::from_state(s.rng)),
      generation_(s.generation),
      next_id_(s.next_id),
      evaluations_(s.evaluations),
      population_(s.population) {
  rank_and_crowd(population_, problem_.objective_count());
}

template <class C>
typename Nsga2Engine<C>::Snapshot Nsga2Engine<C>::snapshot() const {
  return {generation_, next_id_, evaluations_, rng_.state(), population_};
}

template <class C>
void Nsga2Engine<C>::evaluate(std::vector<IndividualType>& individuals) {
  std::vector<GenomeType> genomes;
  genomes.reserve(individuals.size());
  for (const auto& ind : individuals) genomes.push_back(ind.genome);
  std::vector<double> out;
  if (settings_.cache) {
    cache_.evaluate(problem_, genomes, generation_, out);
  } else {
    out.resize(genomes.size() * problem_.objective_count());
    problem_.evaluate(genomes, generation_, out);
  }
  const int m = problem_.objective_count();
  for (std::size_t i = 0; i < individuals.size(); ++i)
    individuals[i].objectives.assign(out.begin() + i * m, out.begin() + (i + 1) * m);
  evaluations_ += individuals.size();
}

template <class C>
std::vector<typename Nsga2Engine<C>::IndividualType> Nsga2Engine<C>::random_population() {
  std::vector<IndividualType> population(settings_.population);
  for (auto& ind : population) {
    ind.id = next_id_++;
    ind.genome = coding_.random_genome(rng_);
  }
  return population;
}

template <class C>
void Nsga2Engine<C>::adopt_initial(std::vector<IndividualType> evaluated) {
  generation_ = 0;
  evaluations_ += evaluated.size();
  population_ = std::move(evaluated);
  rank_and_crowd(population_, problem_.objective_count());
}

template <class C>
void Nsga2Engine<C>::initialize() {
  population_ = random_population();
  generation_ = 0;
  evaluate(population_);
  rank_and_crowd(population_, problem_.objective_count());
}

// N children from N/2 (rounded up) pairs of tournament winners; for odd N the
// last second child is dropped.
template <class C>
std::vector<typename Nsga2Engine<C>::IndividualType> Nsga2Engine<C>::offspring() {
  const int n = settings_.population;
  std::vector<int> rank(n);
  std::vector<double> crowding(n);
  for (int i = 0; i < n; ++i) rank[i] = population_[i].rank, crowding[i] = population_[i].crowding;
  const int pairs = (n + 1) / 2;
  const std::vector<int> parents = tournament_winners(rank, crowding, 2 * pairs, rng_);
  std::vector<IndividualType> children;
  children.reserve(n + 1);
  for (int p = 0; p < pairs; ++p) {
    IndividualType a, b;
    a.genome = population_[parents[2 * p]].genome;
    b.genome = population_[parents[2 * p + 1]].genome;
    coding_.vary(a.genome, b.genome, rng_);
    a.id = next_id_++;
    children.push_back(std::move(a));
    if (static_cast<int>(children.size()) < n) {
      b.id = next_id_++;
      children.push_back(std::move(b));
    }
  }
  return children;
}

// Parents and offspring compete; fill by fronts, the last by crowding.
template <class C>
void Nsga2Engine<C>::survive(std::vector<IndividualType> all) {
  const int n = settings_.population;
  const int m = problem_.objective_count();
  const std::vector<double> rows = objective_rows(all, m);
  const std::vector<int> all_rank = nondominated_ranks(rows, m);
  std::vector<IndividualType> next;
  next.reserve(n);
  for (auto& front : fronts_of(all_rank)) {
    if (static_cast<int>(next.size() + front.size()) > n) {
      const std::vector<double> crowd = crowding_distances(rows, m, front);
      std::vector<int> order(front.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return crowd[a] > crowd[b]; });
      for (int k = 0; static_cast<int>(next.size()) < n; ++k)
        next.push_back(std::move(all[front[order[k]]]));
      break;
    }
    for (const int i : front) next.push_back(std::move(all[i]));
    if (static_cast<int>(next.size()) == n) break;
  }
  population_ = std::move(next);
  // Ranks and crowding of the new population itself drive the next tournaments.
  rank_and_crowd(population_, m);
}

template <class C>
std::vector<typename Nsga2Engine<C>::IndividualType> Nsga2Engine<C>::breed() {
  return offspring();
}

template <class C>
void Nsga2Engine<C>::survive_generation(std::vector<IndividualType> evaluated) {
  ++generation_;
  evaluations_ += evaluated.size();
  survive(std::move(evaluated));
}

template <class C>
void Nsga2Engine<C>::advance() {
  ++generation_;
  std::vector<IndividualType> children = offspring();
  evaluate(children);
  std::vector<IndividualType> all = std::move(population_);
  for (auto& c : children) all.push_back(std::move(c));
  survive(std::move(all));
}

template <class C>
std::vector<typename Nsga2Engine<C>::IndividualType> Nsga2Engine<C>::first_front() const {
  std::vector<IndividualType> front;
  for (const auto& ind : population_)
    if (ind.rank == 0) front.push_back(ind);
  return front;
}

template class BasicEvaluationCache<Genome>;
template class BasicEvaluationCache<RealVector>;
template class Nsga2Engine<BinaryCoding>;
template class Nsga2Engine<RealCoding>;

}  // namespace micro3d
