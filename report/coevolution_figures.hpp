#pragma once
// The progress figures of a co-evolution run (docs/COEVOLUTION.md), drawn
// from the files `micro3d coevolve-measures` writes into the run directory:
// the CIAO plot from ciao.csv, the master tournament from
// master_tournament.csv. Errors (a missing or malformed file) throw
// micro3d::InputError naming it.
#include <string>

#include "report/figure.hpp"
#include "report/matrix_figure.hpp"

namespace micro3d::report {

// Side 0's (the player's) champion of generation i (rows) against side 1's
// (the opponent's) of generation j (columns), coloured by the margin: the
// player's damage done and survival minus the opponent's, blue where the
// player wins, orange where the opponent does.
MatrixFigure ciao_figure(const std::string& run_dir, const std::string& title);

// Each generation's champion's share of wins against every champion of the
// other side, one line per side.
Figure master_tournament_figure(const std::string& run_dir, const std::string& title);

}  // namespace micro3d::report
