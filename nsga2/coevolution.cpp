#include "nsga2/coevolution.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <unordered_set>

#include "nsga2/knee.hpp"

namespace micro3d {

// The engine's view of one side: its genome length and objectives. Genomes
// are scored by games (Coevolution::play_generation), never one by one.
class Coevolution::SideProblem : public Problem {
 public:
  SideProblem(const TwoPlayerGame& game, int side) : game_(game), side_(side) {}
  int genome_bits() const override { return game_.genome_bits(side_); }
  int objective_count() const override { return game_.objective_count(); }
  std::vector<std::string> objective_names() const override { return game_.objective_names(); }
  std::vector<double> reference_point() const override { return game_.reference_point(); }
  void evaluate(std::span<const Genome>, int, std::span<double>) override {
    throw std::logic_error("co-evolution scores genomes by games, not one by one");
  }

 private:
  const TwoPlayerGame& game_;
  int side_;
};

namespace {

constexpr std::uint64_t kSelectionStream = 3;

std::uint64_t side_stream(int side) {
  return 1 + static_cast<std::uint64_t>(side);
}

}  // namespace

std::string game_key(const Genome& g0, const Genome& g1, int scenario) {
  std::string key;
  key.reserve(g0.size() + g1.size() + 5);
  key.append(reinterpret_cast<const char*>(g0.data()), g0.size());
  key.push_back('|');
  key.append(reinterpret_cast<const char*>(g1.data()), g1.size());
  key.push_back('|');
  key.append(reinterpret_cast<const char*>(&scenario), sizeof scenario);
  return key;
}

double game_margin(const GameResult& r) {
  // Each side's sum on its own, so that equal sums (dd0 = dd1 in the micro
  // game, where sv = 1 - the other's dd) give exactly 0, a draw.
  double sums[kGameSides] = {0, 0};
  for (int s = 0; s < kGameSides; ++s)
    for (double v : r.objectives[s]) sums[s] += v;
  return sums[0] - sums[1];
}

int game_winner(const GameResult& r) {
  const double margin = game_margin(r);
  return margin > 0 ? 0 : margin < 0 ? 1 : -1;
}

Coevolution::Coevolution(TwoPlayerGame& game, const CoevolutionSettings& settings,
                         std::uint64_t seed)
    : game_(game), settings_(settings), rng_(derive_seed(seed, kSelectionStream)) {
  check_settings();
  for (int s = 0; s < kGameSides; ++s) {
    problems_[s] = std::make_unique<SideProblem>(game_, s);
    engines_[s] =
        std::make_unique<Nsga2>(*problems_[s], settings_.ga[s], derive_seed(seed, side_stream(s)));
  }
}

Coevolution::Coevolution(TwoPlayerGame& game, const CoevolutionSettings& settings,
                         const Snapshot& snapshot)
    : game_(game),
      settings_(settings),
      rng_(Rng::from_state(snapshot.rng)),
      generation_(snapshot.generation),
      champions_(snapshot.champions),
      hall_of_fame_(snapshot.hall_of_fame),
      beats_(snapshot.beats) {
  check_settings();
  for (int s = 0; s < kGameSides; ++s) {
    problems_[s] = std::make_unique<SideProblem>(game_, s);
    engines_[s] = std::make_unique<Nsga2>(*problems_[s], settings_.ga[s], snapshot.sides[s]);
  }
}

Coevolution::~Coevolution() = default;

void Coevolution::check_settings() const {
  if (settings_.sample < 0 || settings_.hall_of_fame < 0 ||
      settings_.sample + settings_.hall_of_fame < 1)
    throw std::invalid_argument("co-evolution needs at least one opponent per side");
  for (int s = 0; s < kGameSides; ++s)
    if (settings_.ga[s].population < 2)
      throw std::invalid_argument("co-evolution needs populations of at least 2");
}

Coevolution::Snapshot Coevolution::snapshot() const {
  Snapshot s;
  s.generation = generation_;
  s.rng = rng_.state();
  for (int k = 0; k < kGameSides; ++k) s.sides[k] = engines_[k]->snapshot();
  s.champions = champions_;
  s.hall_of_fame = hall_of_fame_;
  s.beats = beats_;
  return s;
}

std::vector<Opponent> Coevolution::choose_opponents(const CoevolutionSettings& settings,
                                                    const std::vector<Individual>& population,
                                                    const std::vector<BeatRecord>& beats,
                                                    const std::vector<Champion>& hall_of_fame,
                                                    bool first_generation, Rng& rng) {
  const std::vector<int> famous =
      hall_of_fame_sample(static_cast<int>(hall_of_fame.size()), settings.hall_of_fame,
                          settings.hall_of_fame_choice, rng);
  std::unordered_set<std::uint64_t> taken;
  for (const int k : famous) taken.insert(hall_of_fame[k].member.id);
  // The sample makes up for a hall of fame still smaller than its share.
  const int wanted = settings.sample + settings.hall_of_fame - static_cast<int>(famous.size());
  std::vector<const Individual*> candidates;
  for (const auto& ind : population)
    if (!taken.count(ind.id)) candidates.push_back(&ind);
  const int n = static_cast<int>(candidates.size());
  std::vector<int> sampled;
  if (first_generation || settings.sampling == Sampling::kRandom) {
    sampled = uniform_sample(n, wanted, rng);
  } else {
    std::unordered_map<std::uint64_t, const std::vector<std::uint64_t>*> record;
    for (const auto& b : beats) record[b.id] = &b.beaten;
    static const std::vector<std::uint64_t> kNone;
    std::vector<std::vector<std::uint64_t>> beaten(n);
    for (int c = 0; c < n; ++c) {
      const auto it = record.find(candidates[c]->id);
      beaten[c] = it == record.end() ? kNone : *it->second;
    }
    const std::vector<int> priority = uniform_sample(n, n, rng);  // ties: at random
    sampled = shared_sample(beaten, wanted, priority);
  }
  std::vector<Opponent> opponents;
  for (const int c : sampled) opponents.push_back({*candidates[c], OpponentSource::kPopulation});
  for (const int k : famous)
    opponents.push_back({hall_of_fame[k].member, OpponentSource::kHallOfFame});
  return opponents;
}

void Coevolution::play_generation(std::array<std::vector<Individual>, kGameSides>& members) {
  const int scenarios = game_.scenario_count();
  const int m = game_.objective_count();
  GenerationGames& g = last_games_;
  g.games.clear();
  g.distinct_games = 0;
  g.simulated = 0;
  g.generation = generation_;

  // Every (member, opponent, scenario) as a row of the generation's games,
  // each id pairing once; every row as one distinct game.
  std::map<std::array<std::uint64_t, 3>, int> row_of;
  std::unordered_map<std::string, int> distinct_of;
  std::vector<std::array<const Genome*, kGameSides>> distinct_genomes;
  std::vector<int> distinct_scenario, row_game;
  std::array<std::vector<std::vector<int>>, kGameSides> member_rows;  // rows by member
  for (int s = 0; s < kGameSides; ++s) {
    member_rows[s].assign(members[s].size(), {});
    for (std::size_t i = 0; i < members[s].size(); ++i) {
      for (const Opponent& o : g.opponents[s]) {
        const Individual& a = s == 0 ? members[s][i] : o.member;
        const Individual& b = s == 0 ? o.member : members[s][i];
        for (int c = 0; c < scenarios; ++c) {
          const auto [it, fresh] =
              row_of.try_emplace({a.id, b.id, static_cast<std::uint64_t>(c)}, g.games.size());
          if (fresh) {
            const auto [d, new_game] =
                distinct_of.try_emplace(game_key(a.genome, b.genome, c), distinct_genomes.size());
            if (new_game) {
              distinct_genomes.push_back({&a.genome, &b.genome});
              distinct_scenario.push_back(c);
            }
            row_game.push_back(d->second);
            g.games.push_back({c, {a.id, b.id}, {}});
          }
          member_rows[s][i].push_back(it->second);
        }
      }
    }
  }
  g.distinct_games = static_cast<int>(distinct_genomes.size());

  // Outcomes: remembered from an earlier generation, or played now.
  const std::uint64_t epoch = game_.epoch(generation_);
  if (!settings_.reuse_games || epoch != remembered_epoch_) remembered_.clear();
  std::vector<GameResult> outcome(distinct_genomes.size());
  std::vector<std::string> keys(distinct_genomes.size());
  for (const auto& [key, d] : distinct_of) keys[d] = key;
  std::vector<GamePairing> todo;
  std::vector<int> todo_index;
  for (int d = 0; d < g.distinct_games; ++d) {
    const auto it = remembered_.find(keys[d]);
    if (it != remembered_.end()) {
      outcome[d] = it->second;
    } else {
      todo.push_back({distinct_genomes[d], distinct_scenario[d]});
      todo_index.push_back(d);
    }
  }
  std::vector<GameResult> played(todo.size());
  if (!todo.empty()) game_.play(todo, generation_, played);
  for (std::size_t t = 0; t < todo.size(); ++t) {
    for (int s = 0; s < kGameSides; ++s)
      if (static_cast<int>(played[t].objectives[s].size()) != m)
        throw std::logic_error("a game returned the wrong number of objectives");
    outcome[todo_index[t]] = std::move(played[t]);
  }
  g.simulated = static_cast<int>(todo.size());
  simulated_ += todo.size();
  remembered_epoch_ = epoch;
  if (settings_.reuse_games) {
    if (remembered_.size() + todo.size() > settings_.remembered_games) remembered_.clear();
    for (int d = 0; d < g.distinct_games; ++d) remembered_.emplace(keys[d], outcome[d]);
  }
  for (std::size_t r = 0; r < g.games.size(); ++r) g.games[r].result = outcome[row_game[r]];

  // Objectives: means over the member's games; beat records: against each
  // opponent, the means over the scenarios.
  for (int s = 0; s < kGameSides; ++s) {
    beats_[s].clear();
    const std::size_t opponents = g.opponents[s].size();
    for (std::size_t i = 0; i < members[s].size(); ++i) {
      const std::vector<int>& rows = member_rows[s][i];
      std::vector<double> total(m, 0);
      BeatRecord record{members[s][i].id, {}};
      for (std::size_t o = 0; o < opponents; ++o) {
        GameResult mean;
        for (int k = 0; k < kGameSides; ++k) mean.objectives[k].assign(m, 0);
        for (int c = 0; c < scenarios; ++c) {
          const GameResult& r = g.games[rows[o * scenarios + c]].result;
          for (int k = 0; k < kGameSides; ++k)
            for (int j = 0; j < m; ++j) mean.objectives[k][j] += r.objectives[k][j] / scenarios;
          for (int j = 0; j < m; ++j) total[j] += r.objectives[s][j];
        }
        if (game_winner(mean) == s) record.beaten.push_back(g.opponents[s][o].member.id);
      }
      for (double& v : total) v /= static_cast<double>(rows.size());
      members[s][i].objectives = std::move(total);
      beats_[s].push_back(std::move(record));
    }
  }
}

void Coevolution::finish_generation() {
  for (int s = 0; s < kGameSides; ++s) {
    // Keep the beat records of the survivors only, in population order.
    std::unordered_map<std::uint64_t, BeatRecord*> by_id;
    for (auto& b : beats_[s]) by_id[b.id] = &b;
    std::vector<BeatRecord> kept;
    for (const auto& ind : engines_[s]->population()) kept.push_back(std::move(*by_id.at(ind.id)));
    beats_[s] = std::move(kept);

    const std::vector<Individual> front = engines_[s]->first_front();
    const Champion champion{generation_, front[knee_index(front)]};
    champions_[s].push_back(champion);
    const bool known =
        std::any_of(hall_of_fame_[s].begin(), hall_of_fame_[s].end(),
                    [&](const Champion& c) { return c.member.id == champion.member.id; });
    if (!known) hall_of_fame_[s].push_back(champion);
  }
}

void Coevolution::initialize() {
  generation_ = 0;
  std::array<std::vector<Individual>, kGameSides> members;
  for (int s = 0; s < kGameSides; ++s) members[s] = engines_[s]->random_population();
  for (int s = 0; s < kGameSides; ++s)
    last_games_.opponents[s] =
        choose_opponents(settings_, members[1 - s], {}, {}, /*first_generation=*/true, rng_);
  play_generation(members);
  for (int s = 0; s < kGameSides; ++s) engines_[s]->adopt_initial(std::move(members[s]));
  finish_generation();
}

void Coevolution::advance() {
  ++generation_;
  for (int s = 0; s < kGameSides; ++s)
    last_games_.opponents[s] =
        choose_opponents(settings_, engines_[1 - s]->population(), beats_[1 - s],
                         hall_of_fame_[1 - s], /*first_generation=*/false, rng_);
  std::array<std::vector<Individual>, kGameSides> members;
  for (int s = 0; s < kGameSides; ++s) {
    members[s] = engines_[s]->population();
    std::vector<Individual> children = engines_[s]->breed();
    members[s].insert(members[s].end(), std::make_move_iterator(children.begin()),
                      std::make_move_iterator(children.end()));
  }
  play_generation(members);
  for (int s = 0; s < kGameSides; ++s) engines_[s]->survive_generation(std::move(members[s]));
  finish_generation();
}

}  // namespace micro3d
