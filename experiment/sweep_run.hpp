#pragma once
// `micro3d sweep`: every cell of a design (experiment/sweep_design.hpp) as a
// resumable experiment directory, DIR/cells/cell-NN/{config,run}, each
// scored on the paper's claims (report/paper_claims.hpp) into claims.json;
// then DIR/sweep.csv (a row per finished cell), DIR/effects.csv and
// DIR/effects.{png,svg} (main effects and two-factor interactions, once
// every cell is done). DIR/sweep.json records what the sweep was made from
// (the design's text and the base configuration's files): another design or
// a changed base configuration under the same DIR is refused. docs/SWEEP.md.
#include <optional>
#include <string>
#include <vector>

#include "experiment/sweep_design.hpp"

namespace micro3d {

struct SweepOptions {
  std::string design;           // the design file
  std::string out;              // the sweep directory
  std::string config_dir;       // the base configuration (empty: resolve_config_dir's)
  std::vector<int> cells;       // 0-based cells to run (empty: all); e.g. one Slurm array task each
  bool summarise_only = false;  // run no cell; only rewrite the tables and figure
  // What each cell runs, instead of the design's `experiment:` (e.g. the
  // fidelity design's cells on random chromosomes alone). Part of the
  // sweep's identity: a directory holds one.
  std::optional<SweepPipeline> pipeline;
  std::string
      scale;  // the cells' scale instead of the design's (empty: the design's); identity too
  // The cells of another plan than the design's own (full or one-at-a-time
  // over its factors: e.g. the fidelity design's readings one at a time
  // beside the shipped default). Identity too.
  std::optional<DesignKind> plan;
  // The given plan's cells ("factor=level,..." or "base", each a cell):
  // e.g. the combination a finished screen's sweep.md says its main effects
  // predict best, to run it as a cell of its own. Identity too.
  std::vector<std::string> levels;
  int threads = 0;
  bool quiet = false;    // no progress at all
  bool verbose = false;  // the cells' experiments' own progress too
};

void run_sweep(const SweepOptions& options);

}  // namespace micro3d
