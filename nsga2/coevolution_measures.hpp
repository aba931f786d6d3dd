#pragma once
// Progress measures of competitive co-evolution, computed by playing the
// champions of a run against each other (docs/COEVOLUTION.md):
//   - the CIAO data (Cliff and Miller 1995, "Current Individual vs Ancestral
//     Opponents"): side 0's champion of generation i against side 1's of
//     generation j, for every i and j (the cells j <= i are side 0's CIAO
//     plot, i <= j side 1's), each cell the means over the scenarios;
//   - the master tournament (Nolfi and Floreano 1998): each generation's
//     champion against every champion of the other side, scored by its
//     share of wins (a draw half) and its mean objectives: the rows and
//     columns of the same matrix.
#include <vector>

#include "nsga2/coevolution.hpp"
#include "nsga2/coevolution_records.hpp"

namespace micro3d {

// Every champion of side 0 against every champion of side 1, row by row
// (side 0's generations outer), each distinct (genome, genome, scenario)
// played once, in the placements of `generation`'s epoch.
std::vector<ChampionGame> champion_games(TwoPlayerGame& game, const std::vector<Champion>& side0,
                                         const std::vector<Champion>& side1, int generation);

// Each champion's score over its games in `games`, side 0's by generation,
// then side 1's.
std::vector<MasterScore> master_tournament(const std::vector<ChampionGame>& games);

}  // namespace micro3d
