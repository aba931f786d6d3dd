#pragma once
// A sweep's page, DIR/sweep.html (docs/SWEEP.md): its finished cells as one
// table, each claim's figures marked where its target is met, a link to
// each cell's own gallery and report, and the effects figure. The rows are
// sweep.md's (experiment/sweep_tables.cpp builds both from the same rows);
// this only writes them as HTML, every text escaped.
#include <string>
#include <vector>

namespace micro3d::report {

struct SweepPageRow {
  int cell = 0;                      // 1-based
  std::string levels;                // "speed=top-speed, turn=slerp", or "none"
  int met = 0;                       // claims met
  std::vector<std::string> figures;  // per claim column, as sweep.md shows it
  std::vector<bool> claim_met;       // per claim column
  std::string gallery, report;       // links relative to the page; "" when absent
};

struct SweepPage {
  std::string title;                // "fidelity.yaml: 20 of 32 cells"
  std::string summary;              // the plan, scale and experiment
  std::vector<std::string> claims;  // column names: "C1", ...
  std::vector<SweepPageRow> rows;
  std::string effects_figure;  // relative link to effects.svg; "" when there is none
  std::string
      effects_title;  // what the figure shows (its alt text; the figure has it as its title)
  // The combination the main effects predict best, once every cell is done:
  // a sentence, and the command that runs it ("" when there is none).
  std::string prediction, prediction_command;
};

// A whole HTML document.
std::string sweep_html(const SweepPage& page);

}  // namespace micro3d::report
