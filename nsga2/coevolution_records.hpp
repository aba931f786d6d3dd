#pragma once
// What the co-evolution progress measures produce (nsga2/coevolution_measures)
// and rundir/measures_csv writes and reads: the standard library only, so
// that report/ reads the measures without the engine.
#include <array>
#include <cstdint>
#include <vector>

namespace micro3d {

// Side 0's champion of one generation against side 1's of another, over
// every scenario.
struct ChampionGame {
  std::array<int, 2> generations{};
  std::array<std::uint64_t, 2> ids{};
  std::array<std::vector<double>, 2> objectives;  // means over the scenarios, each side's view
  double margin = 0;  // side 0's objectives' sum minus side 1's (game_margin)
  int winner = -1;    // 0, 1, or -1 for a draw
};

// A champion's master-tournament score: its games against every champion of
// the other side.
struct MasterScore {
  int side = 0;
  int generation = 0;
  std::uint64_t id = 0;
  int wins = 0, draws = 0, losses = 0;
  double score = 0;                     // (wins + draws / 2) / games
  std::vector<double> mean_objectives;  // over those games, its own view
};

}  // namespace micro3d
