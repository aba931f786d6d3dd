#pragma once
// The one writer and reader of a co-evolution run's progress measures
// (docs/COEVOLUTION.md, "Progress measures"): ciao.csv, every champion of
// side 0 against every champion of side 1 (Cliff and Miller's CIAO data,
// of which the master tournament is the row and column summary), and
// master_tournament.csv (Nolfi and Floreano). The standard library and base
// only, so that report/ draws the figures with the code that wrote them.
#include <array>
#include <cstdint>
#include <string>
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

// generation0,id0,generation1,id1,NAME_0...,NAME_1...,margin,winner
std::string ciao_csv(const std::vector<ChampionGame>& games, const std::vector<std::string>& names);
// Throws InputError "FILE:LINE: ..." for a malformed file.
std::vector<ChampionGame> read_ciao_csv(const std::string& path,
                                        const std::vector<std::string>& names);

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

// side,generation,id,wins,draws,losses,score,mean_NAME...
std::string master_tournament_csv(const std::vector<MasterScore>& scores,
                                  const std::vector<std::string>& names);
std::vector<MasterScore> read_master_tournament_csv(const std::string& path,
                                                    const std::vector<std::string>& names);

}  // namespace micro3d
