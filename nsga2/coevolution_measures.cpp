#include "nsga2/coevolution_measures.hpp"

#include <map>
#include <string>
#include <unordered_map>

namespace micro3d {

std::vector<ChampionGame> champion_games(TwoPlayerGame& game, const std::vector<Champion>& side0,
                                         const std::vector<Champion>& side1, int generation) {
  const int scenarios = game.scenario_count();
  const int m = game.objective_count();
  std::unordered_map<std::string, int> distinct;
  std::vector<GamePairing> pairings;
  std::vector<int> cell_games;  // (cell, scenario) -> distinct game
  for (const Champion& a : side0) {
    for (const Champion& b : side1) {
      for (int c = 0; c < scenarios; ++c) {
        const auto [it, fresh] =
            distinct.try_emplace(game_key(a.member.genome, b.member.genome, c), pairings.size());
        if (fresh) pairings.push_back({{&a.member.genome, &b.member.genome}, c});
        cell_games.push_back(it->second);
      }
    }
  }
  std::vector<GameResult> results(pairings.size());
  if (!pairings.empty()) game.play(pairings, generation, results);

  std::vector<ChampionGame> cells;
  std::size_t next = 0;
  for (const Champion& a : side0) {
    for (const Champion& b : side1) {
      ChampionGame g;
      g.generations = {a.generation, b.generation};
      g.ids = {a.member.id, b.member.id};
      GameResult mean;
      for (int s = 0; s < 2; ++s) mean.objectives[s].assign(m, 0);
      for (int c = 0; c < scenarios; ++c) {
        const GameResult& r = results[cell_games[next++]];
        for (int s = 0; s < 2; ++s)
          for (int k = 0; k < m; ++k) mean.objectives[s][k] += r.objectives[s][k] / scenarios;
      }
      g.margin = game_margin(mean);
      g.winner = game_winner(mean);
      g.objectives = mean.objectives;
      cells.push_back(std::move(g));
    }
  }
  return cells;
}

std::vector<MasterScore> master_tournament(const std::vector<ChampionGame>& games) {
  std::vector<MasterScore> scores;
  for (int s = 0; s < 2; ++s) {
    std::map<int, MasterScore> by_generation;
    std::map<int, int> counts;
    for (const ChampionGame& g : games) {
      MasterScore& score = by_generation[g.generations[s]];
      score.side = s;
      score.generation = g.generations[s];
      score.id = g.ids[s];
      if (score.mean_objectives.empty()) score.mean_objectives.assign(g.objectives[s].size(), 0);
      if (g.winner == s)
        ++score.wins;
      else if (g.winner < 0)
        ++score.draws;
      else
        ++score.losses;
      for (std::size_t k = 0; k < g.objectives[s].size(); ++k)
        score.mean_objectives[k] += g.objectives[s][k];
      ++counts[g.generations[s]];
    }
    for (auto& [generation, score] : by_generation) {
      const int n = counts[generation];
      score.score = (score.wins + 0.5 * score.draws) / n;
      for (double& v : score.mean_objectives) v /= n;
      scores.push_back(std::move(score));
    }
  }
  return scores;
}

}  // namespace micro3d
