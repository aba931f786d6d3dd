#include "experiment/sweep_tables.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "base/atomic_file.hpp"
#include "base/csv_table.hpp"
#include "base/input_error.hpp"
#include "base/text_formats.hpp"
#include "report/effects_figure.hpp"
#include "report/factorial_effects.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

// Exact decimals (base/text_formats): sweep.csv reads back bit for bit.
std::string number(double v) {
  return exact_decimal(v);
}

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string s;
  for (const std::string& p : parts) s += (s.empty() ? "" : sep) + p;
  return s;
}

}  // namespace

std::array<bool, report::kClaimCount> pipeline_claims(SweepPipeline pipeline) {
  std::array<bool, report::kClaimCount> measured{};
  switch (pipeline) {
    case SweepPipeline::kPaper:
      measured.fill(true);
      break;
    case SweepPipeline::kRandomChromosomes:
      measured[3] = measured[4] = true;
      break;
  }
  return measured;
}

std::vector<std::string> sweep_response_names(SweepPipeline pipeline) {
  const auto measured = pipeline_claims(pipeline);
  std::vector<std::string> names = {"claims_met"};
  for (int k = 0; k < report::kClaimCount; ++k)
    if (measured[k]) names.push_back(report::claim_name(k));
  for (const std::string& f : report::claim_figure_names())
    if (measured[report::figure_claim(f)]) names.push_back(f);
  return names;
}

std::vector<double> sweep_responses(const report::PaperClaims& claims) {
  std::vector<double> r = {static_cast<double>(claims.met_count())};
  for (int k = 0; k < report::kClaimCount; ++k)
    if (claims.measured[k]) r.push_back(claims.met[k] ? 1 : 0);
  for (const report::ClaimFigure& f : claims.figures) r.push_back(f.value);
  return r;
}

SweepSummary write_sweep_tables(const std::string& dir, const SweepDesign& design,
                                const std::vector<std::optional<report::PaperClaims>>& cells) {
  SweepSummary summary;
  std::vector<std::string> columns = {"cell"};
  for (const SweepFactor& f : design.factors) columns.push_back(f.name);
  const std::vector<std::string> responses = sweep_response_names(design.pipeline);
  columns.insert(columns.end(), responses.begin(), responses.end());
  std::string csv = csv_header(columns) + "\n";
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (!cells[c]) continue;
    if (cells[c]->measured != pipeline_claims(design.pipeline))
      throw InputError(cell_name(static_cast<int>(c)) +
                       "/claims.json: scores other claims than the design's experiment (" +
                       std::string(name_of(kSweepPipelineNames, design.pipeline)) + ") does");
    ++summary.finished;
    std::vector<std::string> row = {cell_name(static_cast<int>(c))};
    for (std::size_t f = 0; f < design.factors.size(); ++f)
      row.push_back(design.factors[f].levels[design.cells[c][f]].name);
    for (const double v : sweep_responses(*cells[c])) row.push_back(number(v));
    csv += join(row, ",") + "\n";
  }
  write_file_atomically((fs::path(dir) / "sweep.csv").string(), csv);

  // Effects need two-level factors and finished cells that are a regular
  // fraction (report::regular_fraction): all of them, or a half, a quarter,
  // ... of the design (the first 16 cells, or the last 16, of a 32-cell
  // design in standard order: a fraction of lower resolution in the
  // factors that vary there, whose aliases the effects find from the cells
  // themselves). Any other part estimates nothing (two cells that differ in
  // eight factors are one contrast, not eight effects), and no effects file
  // is left from an earlier state.
  const fs::path effects_csv = fs::path(dir) / "effects.csv";
  bool two_level = true;
  for (const SweepFactor& f : design.factors) two_level = two_level && f.levels.size() == 2;
  std::vector<int> done;
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (cells[c]) done.push_back(static_cast<int>(c));
  std::vector<int> varying, fixed;
  bool balanced = two_level && done.size() >= 4;
  if (balanced) {
    std::vector<std::vector<int>> all;
    for (const int c : done) {
      std::vector<int> row;
      for (std::size_t f = 0; f < design.factors.size(); ++f)
        row.push_back(coded_level(design, c, static_cast<int>(f)));
      all.push_back(std::move(row));
    }
    balanced = report::regular_fraction(all);
  }
  for (std::size_t f = 0; balanced && f < design.factors.size(); ++f) {
    int sum = 0;
    for (const int c : done) sum += coded_level(design, c, static_cast<int>(f));
    (std::abs(sum) == static_cast<int>(done.size()) ? fixed : varying)
        .push_back(static_cast<int>(f));
  }
  if (!balanced || varying.empty()) {
    for (const char* name : {"effects.csv", "effects.png", "effects.svg"})
      fs::remove(fs::path(dir) / name);
    return summary;
  }
  std::vector<std::string> factors;
  for (const int f : varying) factors.push_back(design.factors[f].name);
  std::vector<std::vector<int>> coded;
  std::vector<std::vector<double>> values;
  for (const int c : done) {
    std::vector<int> row;
    for (const int f : varying) row.push_back(coded_level(design, c, f));
    coded.push_back(row);
    values.push_back(sweep_responses(*cells[c]));
  }
  const std::vector<report::EffectRow> rows = report::factorial_effects(factors, coded, values);
  std::vector<std::string> header = {"term", "kind", "aliases"};
  header.insert(header.end(), responses.begin(), responses.end());
  std::string out = csv_header(header) + "\n";
  report::EffectsFigure fig;
  fig.title = "Effects on the paper's claims: " + fs::path(design.file).filename().string() + ", " +
              std::to_string(done.size()) + " of " + std::to_string(cells.size()) +
              " cells (second level minus first)";
  fig.columns = {"claims met"};
  const auto measured = pipeline_claims(design.pipeline);
  for (int k = 0; k < report::kClaimCount; ++k)
    if (measured[k]) fig.columns.push_back(report::claim_name(k));
  for (const report::EffectRow& r : rows) {
    std::vector<std::string> line = {r.term, r.interaction ? "interaction" : "main",
                                     join(r.aliases, " ")};
    for (const double e : r.effects) line.push_back(number(e));
    out += join(line, ",") + "\n";
    fig.rows.push_back(r.aliases.empty() ? r.term : r.term + " = " + join(r.aliases, " = "));
    for (std::size_t k = 0; k < fig.columns.size(); ++k) fig.values.push_back(r.effects[k]);
  }
  // A factor held at one level in these cells has no effect to estimate:
  // its row names the level, with no numbers.
  for (const int f : fixed) {
    std::vector<std::string> line = {design.factors[f].name, "fixed",
                                     design.factors[f].levels[design.cells[done[0]][f]].name};
    line.resize(header.size());
    out += join(line, ",") + "\n";
  }
  write_file_atomically(effects_csv.string(), out);
  report::write_effects_figure(fig, (fs::path(dir) / "effects.png").string(),
                               report::FigureFormat::kPng);
  report::write_effects_figure(fig, (fs::path(dir) / "effects.svg").string(),
                               report::FigureFormat::kSvg);
  summary.effects = true;
  return summary;
}

}  // namespace micro3d
