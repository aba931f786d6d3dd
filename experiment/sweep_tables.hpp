#pragma once
// The tables of a sweep directory from its cells' claims: sweep.csv (one row
// per finished cell: its levels, the claims met, each claim and each
// figure), and once every cell is done, effects.csv and effects.{png,svg}
// (report/factorial_effects.hpp: main effects and two-factor interactions
// of every two-level factor on the claims met, each claim and each figure).
#include <optional>
#include <string>
#include <vector>

#include "experiment/sweep_design.hpp"
#include "report/paper_claims.hpp"

namespace micro3d {

struct SweepSummary {
  int finished = 0;
  bool effects = false;  // effects.csv and the figure were written
};

// `cells[c]` is cell c's claims, or nothing if it has not finished. Every
// file is written atomically; an effects file from an earlier design state
// is never left beside a sweep.csv it does not match (both are rewritten).
SweepSummary write_sweep_tables(const std::string& dir, const SweepDesign& design,
                                const std::vector<std::optional<report::PaperClaims>>& cells);

// The responses of a cell, in the order of sweep_response_names(): the
// claims met, then each claim the pipeline measures, then their figures.
std::vector<double> sweep_responses(const report::PaperClaims& claims);
std::vector<std::string> sweep_response_names(SweepPipeline pipeline);

}  // namespace micro3d
