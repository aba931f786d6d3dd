#include "experiment/sweep_tables.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "base/atomic_file.hpp"
#include "base/csv_table.hpp"
#include "base/input_error.hpp"
#include "base/text_formats.hpp"
#include "report/effects_figure.hpp"
#include "report/factorial_effects.hpp"
#include "report/sweep_page.hpp"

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

namespace {

// The finished cells as rows to read: the levels other than the first, the
// claims met, and each measured claim's figures; sweep.md and sweep.html
// are these rows. Links to a cell's gallery and report where its
// experiment left them.
std::vector<report::SweepPageRow> sweep_rows(
    const std::string& dir, const SweepDesign& design,
    const std::vector<std::optional<report::PaperClaims>>& cells) {
  const auto measured = pipeline_claims(design.pipeline);
  std::vector<report::SweepPageRow> rows;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (!cells[c]) continue;
    report::SweepPageRow r;
    r.cell = static_cast<int>(c) + 1;
    const std::string levels = levels_of(design, design.cells[c]);
    r.levels = levels.empty() ? "none" : levels;
    r.met = cells[c]->met_count();
    for (int k = 0; k < report::kClaimCount; ++k)
      if (measured[k]) {
        r.figures.push_back(report::claim_figures_text(*cells[c], k));
        r.claim_met.push_back(cells[c]->met[k]);
      }
    const fs::path run = fs::path("cells") / cell_name(static_cast<int>(c)) / "run";
    if (fs::exists(fs::path(dir) / run / "gallery" / "index.html"))
      r.gallery = (run / "gallery" / "index.html").string();
    if (fs::exists(fs::path(dir) / run / "report.md")) r.report = (run / "report.md").string();
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string sweep_title(const SweepDesign& design, int finished, std::size_t cells) {
  return fs::path(design.file).filename().string() + ": " + std::to_string(finished) + " of " +
         std::to_string(cells) + " cells";
}

std::string sweep_summary(const SweepDesign& design) {
  return std::string(name_of(kDesignKindNames, design.kind)) + " plan, scale " + design.scale +
         ", experiment " + std::string(name_of(kSweepPipelineNames, design.pipeline)) +
         "; each claim's figures as docs/SWEEP.md defines them.";
}

std::vector<std::string> claim_columns(const SweepDesign& design) {
  const auto measured = pipeline_claims(design.pipeline);
  std::vector<std::string> columns;
  for (int k = 0; k < report::kClaimCount; ++k)
    if (measured[k]) columns.push_back(report::claim_name(k));
  return columns;
}

// sweep.md: the page's rows as a markdown table (to read, and to paste
// into a report), "**met**" where a claim's target is.
std::string sweep_markdown(const report::SweepPage& page) {
  std::string md = "# " + page.title + "\n\n" + page.summary + "\n\n";
  md += "| cell | levels other than the first | met |";
  std::string rule = "|---|---|---|";
  for (const std::string& claim : page.claims) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on " " + name.
    md += ' ';
    md += claim;
    md += " |";
    rule += "---|";
  }
  md += "\n" + rule + "\n";
  for (const report::SweepPageRow& r : page.rows) {
    md += "| " + std::to_string(r.cell) + " | " + r.levels + " | " + std::to_string(r.met) + " |";
    for (std::size_t k = 0; k < r.figures.size(); ++k)
      md += std::string(" ") + (r.claim_met[k] ? "**met** " : "") + r.figures[k] + " |";
    md += "\n";
  }
  if (!page.prediction.empty())
    md += "\n## Predicted best\n\n" + page.prediction + "\n\n```\n" + page.prediction_command +
          "\n```\n";
  return md;
}

// The combination the main effects predict best (see predict_best).
struct Prediction {
  std::vector<int> levels;             // per factor
  double claims_met = 0;               // the additive model's figure
  double mean = 0;                     // the cells' mean claims met
  std::vector<std::string> no_effect;  // factors whose main effect is 0
  // Each measured claim's own additive model at those levels (a linear
  // probability of meeting it), by claim name.
  std::vector<std::pair<std::string, double>> claims;
};

// effects.csv's text and its figure, and for a whole design the prediction.
struct EffectsTable {
  std::string csv;
  report::EffectsFigure figure;
  std::optional<Prediction> prediction;
};

// A screen's usual next step (confirmation): each factor at the level its
// main effect on the claims met favours, ties (an effect of 0) at the
// first level, so that a factor the screen cannot tell apart stays at the
// base configuration's reading. The additive model's figure is the mean
// plus half of every main effect's size, and the same model of each claim
// at those levels says which claims it expects. Main effects only: in a
// resolution-IV design they are clear of two-factor interactions, which the
// prediction leaves out, so the confirmation run is what decides.
// `values[c]` are cell c's responses (sweep_responses order).
Prediction predict_best(const SweepDesign& design, const std::vector<report::EffectRow>& rows,
                        const std::vector<std::vector<double>>& values) {
  const std::vector<std::string> names = sweep_response_names(design.pipeline);
  // Responses 1 .. claims are the measured claims (sweep_responses).
  const auto measured = pipeline_claims(design.pipeline);
  const auto claims = static_cast<std::size_t>(std::count(measured.begin(), measured.end(), true));
  std::vector<double> predicted(claims + 1, 0);
  for (const std::vector<double>& v : values)
    for (std::size_t k = 0; k <= claims; ++k)
      predicted[k] += v[k] / static_cast<double>(values.size());
  Prediction p;
  p.levels.assign(design.factors.size(), 0);
  p.mean = predicted[0];
  for (std::size_t f = 0; f < design.factors.size(); ++f) {
    const std::string& name = design.factors[f].name;
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const report::EffectRow& r) {
      return !r.interaction && r.term == name;
    });
    if (row == rows.end()) continue;
    const double e = row->effects[0];
    if (e > 0) p.levels[f] = 1;
    if (e == 0) p.no_effect.push_back(name);
    const double side = p.levels[f] == 1 ? 0.5 : -0.5;
    for (std::size_t k = 0; k <= claims; ++k) predicted[k] += side * row->effects[k];
  }
  p.claims_met = predicted[0];
  for (std::size_t k = 1; k <= claims; ++k) p.claims.push_back({names[k], predicted[k]});
  return p;
}

EffectsTable start_table(const SweepDesign& design, const std::string& title) {
  EffectsTable t;
  std::vector<std::string> header = {"term", "kind", "aliases"};
  const std::vector<std::string> responses = sweep_response_names(design.pipeline);
  header.insert(header.end(), responses.begin(), responses.end());
  t.csv = csv_header(header) + "\n";
  t.figure.title = title;
  t.figure.columns = {"claims met"};
  const auto measured = pipeline_claims(design.pipeline);
  for (int k = 0; k < report::kClaimCount; ++k)
    if (measured[k]) t.figure.columns.push_back(report::claim_name(k));
  return t;
}

void add_row(EffectsTable& t, const std::string& term, const std::string& kind,
             const std::vector<std::string>& aliases, const std::vector<double>& effects) {
  std::vector<std::string> line = {term, kind, join(aliases, " ")};
  for (const double e : effects) line.push_back(number(e));
  t.csv += join(line, ",") + "\n";
  t.figure.rows.push_back(aliases.empty() ? term : term + " = " + join(aliases, " = "));
  for (std::size_t k = 0; k < t.figure.columns.size(); ++k) t.figure.values.push_back(effects[k]);
}

// The cells' coded levels (-1, +1) of the given factors, a row per cell.
std::vector<std::vector<int>> coded_rows(const SweepDesign& design, const std::vector<int>& cells,
                                         const std::vector<int>& factors) {
  std::vector<std::vector<int>> rows;
  for (const int c : cells) {
    std::vector<int> row;
    for (const int f : factors) row.push_back(coded_level(design, c, f));
    rows.push_back(std::move(row));
  }
  return rows;
}

bool regular_cells(const SweepDesign& design, const std::vector<int>& cells) {
  if (cells.size() < 4) return false;
  std::vector<int> all(design.factors.size());
  for (std::size_t f = 0; f < all.size(); ++f) all[f] = static_cast<int>(f);
  return report::regular_fraction(coded_rows(design, cells, all));
}

// While a long sweep runs, its finished cells are rarely a regular part,
// but often hold one half of the design: the cells where a factor, or a
// product of the design's base factors (all of a full factorial's), is at
// one sign. The first such half in order (single factors first, then
// products of two, ...), or none; `part` names it ("stats = engine",
// "chain*speed = +1").
std::vector<int> finished_half(const SweepDesign& design,
                               const std::vector<std::optional<report::PaperClaims>>& cells,
                               std::string& part) {
  std::vector<int> base = design.base;
  if (design.kind != DesignKind::kFractional)
    for (std::size_t f = 0; f < design.factors.size(); ++f) base.push_back(static_cast<int>(f));
  const int m = static_cast<int>(base.size());
  if (m < 3 || m > 16 || cells.size() != std::size_t{1} << m) return {};
  std::vector<unsigned> words;
  for (unsigned w = 1; w < (1u << m); ++w) words.push_back(w);
  std::stable_sort(words.begin(), words.end(),
                   [](unsigned a, unsigned b) { return std::popcount(a) < std::popcount(b); });
  for (const unsigned w : words) {
    for (const int sign : {-1, 1}) {
      std::vector<int> half;
      bool finished = true;
      for (std::size_t c = 0; finished && c < cells.size(); ++c) {
        int product = 1;
        for (int b = 0; b < m; ++b)
          if (w >> b & 1) product *= coded_level(design, static_cast<int>(c), base[b]);
        if (product != sign) continue;
        finished = cells[c].has_value();
        half.push_back(static_cast<int>(c));
      }
      if (!finished) continue;
      std::vector<std::string> names;
      for (int b = 0; b < m; ++b)
        if (w >> b & 1) names.push_back(design.factors[base[b]].name);
      if (names.size() == 1)
        part = names[0] + " = " + design.factors[base[std::countr_zero(w)]].levels[sign > 0].name;
      else
        part = join(names, "*") + (sign > 0 ? " = +1" : " = -1");
      return half;
    }
  }
  return {};
}

// Effects need two-level factors and finished cells that are a regular
// fraction (report::regular_fraction): all of them, or a half, a quarter,
// ... of the design (the first 16 cells, or the last 16, of a 32-cell
// design in standard order: a fraction of lower resolution in the factors
// that vary there, whose aliases the effects find from the cells
// themselves). Otherwise a finished half of the design, if there is one
// (finished_half). Any other part estimates nothing (two cells that differ
// in eight factors are one contrast, not eight effects).
std::optional<EffectsTable> factorial_table(
    const SweepDesign& design, const std::vector<std::optional<report::PaperClaims>>& cells) {
  for (const SweepFactor& f : design.factors)
    if (f.levels.size() != 2) return std::nullopt;
  std::vector<int> done;
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (cells[c]) done.push_back(static_cast<int>(c));
  std::string part;  // which half, when the effects are a finished half's
  if (!regular_cells(design, done)) {
    done = finished_half(design, cells, part);
    if (done.empty()) return std::nullopt;
  }
  std::vector<int> varying, fixed;
  for (std::size_t f = 0; f < design.factors.size(); ++f) {
    int sum = 0;
    for (const int c : done) sum += coded_level(design, c, static_cast<int>(f));
    (std::abs(sum) == static_cast<int>(done.size()) ? fixed : varying)
        .push_back(static_cast<int>(f));
  }
  if (varying.empty()) return std::nullopt;
  std::vector<std::string> factors;
  for (const int f : varying) factors.push_back(design.factors[f].name);
  const std::vector<std::vector<int>> coded = coded_rows(design, done, varying);
  std::vector<std::vector<double>> values;
  for (const int c : done) values.push_back(sweep_responses(*cells[c]));
  EffectsTable t = start_table(
      design, "Effects on the paper's claims: " + fs::path(design.file).filename().string() + ", " +
                  std::to_string(done.size()) + " of " + std::to_string(cells.size()) + " cells" +
                  (part.empty() ? "" : " (" + part + ")") + ", second level minus first");
  const std::vector<report::EffectRow> rows = report::factorial_effects(factors, coded, values);
  for (const report::EffectRow& r : rows)
    add_row(t, r.term, r.interaction ? "interaction" : "main", r.aliases, r.effects);
  if (done.size() == cells.size()) t.prediction = predict_best(design, rows, values);
  // A factor held at one level in these cells has no effect to estimate:
  // its row names the level, with no numbers.
  const std::size_t width = 3 + sweep_response_names(design.pipeline).size();
  for (const int f : fixed) {
    std::vector<std::string> line = {design.factors[f].name, "fixed",
                                     design.factors[f].levels[design.cells[done[0]][f]].name};
    line.resize(width);
    t.csv += join(line, ",") + "\n";
  }
  return t;
}

// One factor at a time: each finished cell's responses minus the base
// cell's (cell 1), a row per changed level ("speed=top-speed"), once the
// base and at least one other cell are done.
std::optional<EffectsTable> one_at_a_time_table(
    const SweepDesign& design, const std::vector<std::optional<report::PaperClaims>>& cells) {
  if (cells.empty() || !cells[0]) return std::nullopt;
  const std::vector<double> base = sweep_responses(*cells[0]);
  EffectsTable t = start_table(
      design, "Each reading beside the base: " + fs::path(design.file).filename().string() +
                  " one factor at a time (the cell minus cell 1)");
  int rows = 0;
  for (std::size_t c = 1; c < cells.size(); ++c) {
    if (!cells[c]) continue;
    const int f = changed_factor(design, static_cast<int>(c));
    std::vector<double> diff = sweep_responses(*cells[c]);
    for (std::size_t k = 0; k < diff.size(); ++k) diff[k] -= base[k];
    add_row(t, design.factors[f].name + "=" + design.factors[f].levels[design.cells[c][f]].name,
            "one-at-a-time", {}, diff);
    ++rows;
  }
  if (rows == 0) return std::nullopt;
  return t;
}

std::string prediction_text(const SweepDesign& design,
                            const std::vector<std::optional<report::PaperClaims>>& cells,
                            const Prediction& p) {
  const std::string levels = levels_of(design, p.levels);
  char figures[160];
  std::snprintf(figures, sizeof figures,
                ": %.2f claims met by the additive model (the cells' mean, %.2f, plus half of "
                "each main effect's size)",
                p.claims_met, p.mean);
  std::string text = "The main effects on the claims met predict the most at " +
                     (levels.empty() ? std::string("every factor's first level") : levels) +
                     figures + ".";
  if (!p.no_effect.empty())
    text += " No effect, so at the first level: " + join(p.no_effect, ", ") + ".";
  std::vector<std::string> expected, not_expected;
  for (const auto& [claim, probability] : p.claims)
    (probability >= 0.5 ? expected : not_expected).push_back(claim);
  text +=
      " Claim by claim (each claim's own main effects at these levels, a linear probability "
      "of meeting it): " +
      (expected.empty() ? std::string("none") : join(expected, ", ")) +
      " expected (one half or more)" +
      (not_expected.empty() ? std::string("") : ", " + join(not_expected, ", ") + " not") + ".";
  const auto cell = std::find(design.cells.begin(), design.cells.end(), p.levels);
  if (cell != design.cells.end()) {
    const int c = static_cast<int>(cell - design.cells.begin());
    text += " Cell " + std::to_string(c + 1) + " is that combination; it met " +
            std::to_string(cells[c]->met_count()) + ".";
  } else {
    text +=
        " No cell of the design is that combination: the command below runs it as a sweep "
        "of one cell (with this sweep's --config-dir, if it had one), the screen's "
        "confirmation run.";
  }
  return text;
}

std::string prediction_command(const SweepDesign& design, const Prediction& p) {
  const std::string levels = levels_of(design, p.levels, ",");
  std::string command = "micro3d sweep --design " + design.file + " --levels '" +
                        (levels.empty() ? "base" : levels) + "' --scale " + design.scale;
  if (design.pipeline != SweepPipeline::kPaper)
    command += " --experiment " + std::string(name_of(kSweepPipelineNames, design.pipeline));
  return command + " --out DIR";
}

}  // namespace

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
  report::SweepPage page;
  page.title = sweep_title(design, summary.finished, cells.size());
  page.summary = sweep_summary(design);
  page.claims = claim_columns(design);
  page.rows = sweep_rows(dir, design, cells);

  // Given cells are whatever a user named: no plan to estimate effects from.
  std::optional<EffectsTable> table;
  if (design.kind == DesignKind::kOneAtATime) table = one_at_a_time_table(design, cells);
  if (design.kind == DesignKind::kFull || design.kind == DesignKind::kFractional)
    table = factorial_table(design, cells);
  if (table) {
    write_file_atomically((fs::path(dir) / "effects.csv").string(), table->csv);
    report::write_effects_figure(table->figure, (fs::path(dir) / "effects.png").string(),
                                 report::FigureFormat::kPng);
    report::write_effects_figure(table->figure, (fs::path(dir) / "effects.svg").string(),
                                 report::FigureFormat::kSvg);
    summary.effects = true;
    page.effects_figure = "effects.svg";
    page.effects_title = table->figure.title;
    if (table->prediction) {
      page.prediction = prediction_text(design, cells, *table->prediction);
      page.prediction_command = prediction_command(design, *table->prediction);
    }
  } else {
    for (const char* name : {"effects.csv", "effects.png", "effects.svg"})
      fs::remove(fs::path(dir) / name);
  }
  write_file_atomically((fs::path(dir) / "sweep.md").string(), sweep_markdown(page));
  write_file_atomically((fs::path(dir) / "sweep.html").string(), report::sweep_html(page));
  return summary;
}

}  // namespace micro3d
