// The sweep's pieces in-process: designs (cells, resolution, balance),
// configuration edits, the effects of a factorial, and the paper's claims
// scored from a constructed experiment directory.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "base/csv_table.hpp"
#include "base/input_error.hpp"
#include "experiment/sweep_config.hpp"
#include "experiment/sweep_design.hpp"
#include "experiment/sweep_tables.hpp"
#include "report/factorial_effects.hpp"
#include "report/objective_stats.hpp"
#include "report/paper_claims.hpp"
#include "tests/cli_runner.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

int lines_of(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

const std::string kFidelity = MICRO3D_TEST_CONFIG_DIR "/sweeps/fidelity.yaml";

std::string message_of(const std::string& name, const std::string& text) {
  try {
    parse_sweep_design(name, text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A design over factors a, b, c, d with the given design section.
std::string design_text(const std::string& design) {
  std::string t = "sweep: {experiment: paper, scale: quick}\nfactors:\n";
  for (const char* f : {"a", "b", "c", "d"})
    t += std::string("  ") + f +
         ":\n    levels:\n      low:\n      high:\n        world.yaml: {world.dt: 0.2}\n";
  return t + design;
}

TEST(SweepDesign, FidelityIsSixteenFactorsInThirtyTwoBalancedOrthogonalCells) {
  const SweepDesign d = load_sweep_design(kFidelity);
  ASSERT_EQ(d.factors.size(), 16u);
  ASSERT_EQ(d.cells.size(), 32u);
  EXPECT_EQ(d.resolution, 4);
  EXPECT_EQ(d.scale, "screen");
  for (std::size_t f = 0; f < 16; ++f) {
    int high = 0;
    for (int c = 0; c < 32; ++c) high += coded_level(d, c, static_cast<int>(f)) > 0;
    EXPECT_EQ(high, 16) << d.factors[f].name;
    for (std::size_t g = f + 1; g < 16; ++g) {
      int dot = 0;
      for (int c = 0; c < 32; ++c)
        dot += coded_level(d, c, static_cast<int>(f)) * coded_level(d, c, static_cast<int>(g));
      EXPECT_EQ(dot, 0) << d.factors[f].name << " and " << d.factors[g].name;
    }
  }
  // The first cell is configs/ as shipped: every factor at its first level.
  for (std::size_t f = 0; f < 16; ++f) EXPECT_EQ(d.cells[0][f], 0);
  EXPECT_EQ(cell_name(0), "cell-01");
}

TEST(SweepDesign, ResolutionIsTheShortestWordOfTheDefiningRelation) {
  // 2^(3-1), c = ab: I = abc, resolution III.
  EXPECT_EQ(design_resolution(3, {0, 1}, {{}, {}, {0, 1}}), 3);
  // 2^(4-1), d = abc: I = abcd, resolution IV.
  EXPECT_EQ(design_resolution(4, {0, 1, 2}, {{}, {}, {}, {0, 1, 2}}), 4);
  // 2^(4-2), c = ab, d = ab: c and d share a column, I = cd.
  EXPECT_EQ(design_resolution(4, {0, 1}, {{}, {}, {0, 1}, {0, 1}}), 2);
  // No generator: a full factorial.
  EXPECT_GE(design_resolution(2, {0, 1}, {{}, {}}), 5);
}

TEST(SweepDesign, FullFactorialEnumeratesEveryCombinationFirstFactorFastest) {
  const SweepDesign d = parse_sweep_design("d.yaml", design_text("design: {kind: full}\n"));
  ASSERT_EQ(d.cells.size(), 16u);
  EXPECT_EQ(d.cells[1], (std::vector<int>{1, 0, 0, 0}));
  EXPECT_EQ(d.cells[2], (std::vector<int>{0, 1, 0, 0}));
  EXPECT_EQ(d.cells[15], (std::vector<int>{1, 1, 1, 1}));
}

TEST(SweepDesign, OneAtATimeIsTheBaseThenEachOtherLevelAlone) {
  const SweepDesign d =
      parse_sweep_design("d.yaml", design_text("design: {kind: one-at-a-time}\n"));
  ASSERT_EQ(d.cells.size(), 5u);
  EXPECT_EQ(d.cells[0], (std::vector<int>{0, 0, 0, 0}));
  EXPECT_EQ(changed_factor(d, 0), -1);
  for (int f = 0; f < 4; ++f) {
    std::vector<int> cell(4, 0);
    cell[f] = 1;
    EXPECT_EQ(d.cells[f + 1], cell);
    EXPECT_EQ(changed_factor(d, f + 1), f);
  }
  // The fidelity design's readings one at a time beside the default: the
  // base, then a cell per factor; its fractional plan is gone.
  SweepDesign fidelity = load_sweep_design(kFidelity);
  replan_sweep_design(fidelity, DesignKind::kOneAtATime);
  ASSERT_EQ(fidelity.cells.size(), 17u);
  EXPECT_EQ(fidelity.declared, DesignKind::kFractional);
  EXPECT_EQ(fidelity.cells[0], std::vector<int>(16, 0));
  EXPECT_EQ(fidelity.factors[changed_factor(fidelity, 5)].name, "targeting");
  EXPECT_THROW(replan_sweep_design(fidelity, DesignKind::kFull), InputError);  // 65 536 cells
}

// The 2^(4-1) fraction of a, b, c and d = abc (resolution IV), d.yaml.
SweepDesign half_fraction_abcd() {
  return parse_sweep_design(
      "d.yaml", design_text("design: {kind: fractional, base: [a, b, c], generators: {d: a*b*c}, "
                            "resolution: 4}\n"));
}

TEST(SweepDesign, FractionalCellsFollowTheirGenerators) {
  const SweepDesign d = half_fraction_abcd();
  ASSERT_EQ(d.cells.size(), 8u);
  for (int c = 0; c < 8; ++c)
    EXPECT_EQ(coded_level(d, c, 3),
              coded_level(d, c, 0) * coded_level(d, c, 1) * coded_level(d, c, 2));
}

TEST(SweepDesign, BadDesignsAreRefusedWithTheirPlace) {
  EXPECT_NE(message_of("d.yaml", design_text("design: {kind: fractional, base: [a, b], generators: "
                                             "{c: a*b, d: a*b}, resolution: 3}\n"))
                .find("these generators give 2"),
            std::string::npos);
  EXPECT_NE(message_of("d.yaml", design_text("design: {kind: fractional, base: [a, b, c], "
                                             "generators: {d: a*b}, resolution: 4}\n"))
                .find("d.yaml:"),
            std::string::npos);
  EXPECT_NE(message_of("d.yaml", design_text("design: {kind: fractional, base: [a, b, c], "
                                             "generators: {d: a*e}, resolution: 3}\n"))
                .find("names no factor 'e'"),
            std::string::npos);
  EXPECT_NE(message_of("d.yaml", design_text("design: {kind: fractional, base: [a, b, c], "
                                             "generators: {}, resolution: 3}\n"))
                .find("no generator for factor 'd'"),
            std::string::npos);
  EXPECT_NE(message_of("d.yaml", design_text("design: {kind: full, extra: 1}\n")).find("extra"),
            std::string::npos);
}

ConfigFiles tiny_files() {
  return {{"world.yaml", "world:\n  dt: 0.1\n  min: [0, 0, 0]\n"},
          {"scenarios.yaml", "scenarios:\n  s:\n    groups:\n      - {count: 3, radius: 400}\n"}};
}

ConfigEdit edit(const std::string& file, std::vector<std::string> path, const std::string& value) {
  return {file, std::move(path), YAML::Load(value), "d.yaml:7:9"};
}

TEST(SweepConfig, EditsSetAddAndRemoveKeysAndNameTheirPlaceWhenWrong) {
  ConfigFiles f = tiny_files();
  apply_config_edits(f,
                     {edit("world.yaml", {"world", "dt"}, "0.2"),
                      edit("scenarios.yaml", {"scenarios", "s", "groups", "0", "half_side"}, "100"),
                      edit("scenarios.yaml", {"scenarios", "s", "groups", "0", "radius"}, "~")});
  const YAML::Node w = YAML::Load(f["world.yaml"]);
  EXPECT_EQ(w["world"]["dt"].as<double>(), 0.2);
  EXPECT_EQ(w["world"]["min"].size(), 3u);  // the rest of the file is kept
  const YAML::Node g = YAML::Load(f["scenarios.yaml"])["scenarios"]["s"]["groups"][0];
  EXPECT_EQ(g["half_side"].as<int>(), 100);
  EXPECT_FALSE(g["radius"]);
  EXPECT_EQ(g["count"].as<int>(), 3);

  auto error = [&](const ConfigEdit& e) {
    ConfigFiles copy = tiny_files();
    try {
      apply_config_edits(copy, {e});
    } catch (const InputError& x) {
      return std::string(x.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(edit("world.yaml", {"wrold", "dt"}, "1")),
            "d.yaml:7:9: world.yaml has no key 'wrold'");
  EXPECT_EQ(error(edit("units.yaml", {"units"}, "1")),
            "d.yaml:7:9: the configuration has no file 'units.yaml'");
  EXPECT_EQ(error(edit("scenarios.yaml", {"scenarios", "s", "groups", "4", "count"}, "1")),
            "d.yaml:7:9: scenarios.yaml has no key 'scenarios.s.groups.4'");
  EXPECT_EQ(error(edit("world.yaml", {"world", "nothing"}, "~")),
            "d.yaml:7:9: world.yaml has no key 'world.nothing'");

  // The same message from a design file's own edit: its line and column,
  // one separator.
  const SweepDesign d = parse_sweep_design(
      "d.yaml",
      "sweep: {experiment: paper, scale: quick}\nfactors:\n"
      "  a:\n    levels:\n      low:\n      high:\n        world.yaml: {wrold.dt: 0.2}\n"
      "design: {kind: full}\n");
  try {
    cell_config(d, 1, tiny_files());
    ADD_FAILURE() << "an edit of a missing key was applied";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "d.yaml:7:32: world.yaml has no key 'wrold'");
  }
}

// Every shipped design's every cell, under its own plan and one factor at a
// time, applies to the shipped configuration: each edit's file and the keys
// above its last exist (a path that names nothing there is refused, so this
// fails on a design that a rename of a file or section broke; a misspelt
// last key is added, and the loaders refuse it as an unknown key).
TEST(SweepConfig, EveryShippedDesignsCellsApplyToTheShippedConfiguration) {
  const ConfigFiles base = read_config_files(MICRO3D_TEST_CONFIG_DIR);
  int designs = 0;
  for (const auto& entry : fs::directory_iterator(MICRO3D_TEST_CONFIG_DIR "/sweeps")) {
    if (entry.path().extension() != ".yaml") continue;
    ++designs;
    for (const bool one_at_a_time : {false, true}) {
      SweepDesign d = load_sweep_design(entry.path().string());
      if (one_at_a_time) replan_sweep_design(d, DesignKind::kOneAtATime);
      for (std::size_t c = 0; c < d.cells.size(); ++c) {
        SCOPED_TRACE(entry.path().filename().string() + " cell " + std::to_string(c + 1));
        EXPECT_NO_THROW(cell_config(d, static_cast<int>(c), base));
      }
    }
  }
  EXPECT_GE(designs, 3);
  // The replicates' cells are other draws and nothing else.
  const SweepDesign r = load_sweep_design(MICRO3D_TEST_CONFIG_DIR "/sweeps/replicates.yaml");
  ASSERT_EQ(r.cells.size(), 4u);
  EXPECT_TRUE(first_difference(cell_config(r, 0, base), base).empty());
  const ConfigFiles second = cell_config(r, 1, base);
  EXPECT_EQ(YAML::Load(second.at("experiments/paper.yaml"))["paper"]["statistics_seed"].as<int>(),
            2027);
  EXPECT_EQ(YAML::Load(second.at("experiments/paper-vultures.yaml"))["experiment"]["placement_seed"]
                .as<int>(),
            2);
  int changed = 0;
  for (const auto& [path, text] : second) changed += text != base.at(path);
  EXPECT_EQ(changed, 3);  // paper.yaml and the two experiments' maps
}

TEST(SweepConfig, TwoFactorsSettingOneKeyAreRefused) {
  const std::string text =
      "sweep: {experiment: paper, scale: quick}\nfactors:\n"
      "  a:\n    levels:\n      low:\n      high:\n        world.yaml: {world.dt: 0.2}\n"
      "  b:\n    levels:\n      low:\n      high:\n        world.yaml: {world: {dt: 0.3}}\n"
      "design: {kind: full}\n";
  const SweepDesign d = parse_sweep_design("d.yaml", text);
  EXPECT_NO_THROW(cell_config(d, 1, tiny_files()));
  try {
    cell_config(d, 3, tiny_files());
    FAIL() << "two factors set world.dt";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("factors 'a' and 'b' both set"), std::string::npos)
        << e.what();
  }
}

TEST(FactorialEffects, MainEffectsAndInteractionsOfAKnownResponse) {
  // y = 3 + 2a - b + 0.5ab on a 2^2 full factorial: each effect is twice
  // its coefficient (the mean at +1 minus the mean at -1).
  std::vector<std::vector<int>> coded;
  std::vector<std::vector<double>> y;
  for (int a : {-1, 1})
    for (int b : {-1, 1}) {
      coded.push_back({a, b});
      y.push_back({3 + 2.0 * a - b + 0.5 * a * b});
    }
  const auto rows = report::factorial_effects({"a", "b"}, coded, y);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].term, "a");
  EXPECT_DOUBLE_EQ(rows[0].effects[0], 4);
  EXPECT_DOUBLE_EQ(rows[1].effects[0], -2);
  EXPECT_EQ(rows[2].term, "a:b");
  EXPECT_TRUE(rows[2].interaction);
  EXPECT_DOUBLE_EQ(rows[2].effects[0], 1);
}

TEST(FactorialEffects, AliasedTermsAreOneRowNamingTheOthers) {
  // 2^(3-1) with c = ab: a:b is c's column, a:c is b's, b:c is a's.
  std::vector<std::vector<int>> coded;
  std::vector<std::vector<double>> y;
  for (int a : {-1, 1})
    for (int b : {-1, 1}) {
      coded.push_back({a, b, a * b});
      y.push_back({static_cast<double>(a)});
    }
  const auto rows = report::factorial_effects({"a", "b", "c"}, coded, y);
  ASSERT_EQ(rows.size(), 3u);  // no interaction has a column of its own
  EXPECT_EQ(rows[0].aliases, std::vector<std::string>{"b:c"});
  EXPECT_EQ(rows[2].aliases, std::vector<std::string>{"a:b"});
  EXPECT_DOUBLE_EQ(rows[0].effects[0], 2);
  EXPECT_DOUBLE_EQ(rows[1].effects[0], 0);
}

TEST(FactorialEffects, RegularFractionsAreCosetsOfASubgroup) {
  // 2^3 full factorial in standard order (a fastest).
  std::vector<std::vector<int>> full;
  for (int c : {-1, 1})
    for (int b : {-1, 1})
      for (int a : {-1, 1}) full.push_back({a, b, c});
  EXPECT_TRUE(report::regular_fraction(full));
  auto rows = [&](std::initializer_list<int> which) {
    std::vector<std::vector<int>> r;
    for (const int i : which) r.push_back(full[i]);
    return r;
  };
  EXPECT_TRUE(report::regular_fraction(rows({0, 1, 2, 3})));   // c = -1: the first half
  EXPECT_TRUE(report::regular_fraction(rows({4, 5, 6, 7})));   // c = +1: the last half
  EXPECT_TRUE(report::regular_fraction(rows({1, 2, 4, 7})));   // abc = +1, not a prefix
  EXPECT_TRUE(report::regular_fraction(rows({5, 7})));         // a = +1, c = +1
  EXPECT_FALSE(report::regular_fraction(rows({0, 1, 2, 4})));  // four cells, no coset
  EXPECT_FALSE(report::regular_fraction(rows({0, 1, 2})));     // not a power of two
  EXPECT_FALSE(report::regular_fraction(rows({0, 0})));        // a repeated run
  EXPECT_FALSE(report::regular_fraction(rows({3})));
}

TEST(FactorialEffects, AConstantColumnHasNoRow) {
  // The half c = +1 of a 2^3 with a factor c passed along: c and every
  // pair's column that is constant estimate nothing.
  std::vector<std::vector<int>> coded;
  std::vector<std::vector<double>> y;
  for (int b : {-1, 1})
    for (int a : {-1, 1}) {
      coded.push_back({a, b, 1});
      y.push_back({static_cast<double>(a + b)});
    }
  const auto rows = report::factorial_effects({"a", "b", "c"}, coded, y);
  ASSERT_EQ(rows.size(), 3u);  // a, b, a:b; no c, a:c is a's column, b:c is b's
  EXPECT_EQ(rows[0].aliases, std::vector<std::string>{"a:c"});
  EXPECT_EQ(rows[2].term, "a:b");
  EXPECT_DOUBLE_EQ(rows[0].effects[0], 2);
  EXPECT_DOUBLE_EQ(rows[2].effects[0], 0);
}

report::PaperClaims claims_with(double figure) {
  report::PaperClaims c;
  c.measured.fill(true);
  for (const std::string& name : report::claim_figure_names()) c.figures.push_back({name, 0});
  c.figures[2].value = figure;  // c2_top_damage
  c.met[1] = figure >= 0.85;
  return c;
}

std::string read_file_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PaperClaims, FiguresReadAsATableCellWithTheirUnits) {
  report::PaperClaims c;
  c.measured.fill(true);
  const std::vector<double> values = {4,      0.7777777, 0.7333,  1.0,     1,      0.29508, 0.69022,
                                      0.2586, 0.5170,    0.40929, 0.25933, 2.3146, -0.75,   0.5556};
  ASSERT_EQ(values.size(), report::claim_figure_names().size());
  for (std::size_t k = 0; k < values.size(); ++k)
    c.figures.push_back({report::claim_figure_names()[k], values[k]});
  EXPECT_EQ(report::claim_figures_text(c, 0), "4 pts, 0.778");
  EXPECT_EQ(report::claim_figures_text(c, 1), "0.733");
  EXPECT_EQ(report::claim_figures_text(c, 2), "1.000, 1 pt");
  EXPECT_EQ(report::claim_figures_text(c, 3), "(0.295, 0.690)");
  EXPECT_EQ(report::claim_figures_text(c, 6), "+2.3, -0.75");
  EXPECT_EQ(report::claim_figures_text(c, 7), "0.556");
  c.measured[7] = false;
  EXPECT_EQ(report::claim_figures_text(c, 7), "");
}

TEST(SweepTables, EffectsWaitForABalancedSetOfCellsAndNameWhatIsFixed) {
  // 2^(4-1), d = abc, in standard order: the first half has c at its first
  // level and is a resolution III fraction of a, b and d (d = -ab there).
  const SweepDesign d = half_fraction_abcd();
  const fs::path dir = test::temp_path("tables");
  fs::create_directories(dir);
  std::vector<std::optional<report::PaperClaims>> cells(8);
  // c2_top_damage = 0.5 + 0.2 a (coded): a's effect is 0.4.
  auto fill = [&](int c) { cells[c] = claims_with(0.5 + 0.2 * coded_level(d, c, 0)); };
  for (int c = 0; c < 3; ++c) fill(c);
  EXPECT_FALSE(write_sweep_tables(dir.string(), d, cells).effects);  // unbalanced
  EXPECT_FALSE(fs::exists(dir / "effects.csv"));
  fill(3);
  ASSERT_TRUE(write_sweep_tables(dir.string(), d, cells).effects);
  const std::string half = read_file_text(dir / "effects.csv");
  EXPECT_NE(half.find("\na,main,-b:d,"), std::string::npos) << half;
  EXPECT_NE(half.find("\nc,fixed,low,"), std::string::npos) << half;
  const std::vector<std::string> names = sweep_response_names(SweepPipeline::kPaper);
  const std::size_t column = std::find(names.begin(), names.end(), "c2_top_damage") - names.begin();
  std::vector<std::string> a_row = split_csv_line(half.substr(
      half.find("\na,") + 1, half.find('\n', half.find("\na,") + 1) - half.find("\na,") - 1));
  EXPECT_NEAR(std::stod(a_row[3 + column]), 0.4, 1e-12);
  // One more cell beyond the half: not regular, so the finished half's
  // effects stand, named in the figure's title.
  fill(5);
  ASSERT_TRUE(write_sweep_tables(dir.string(), d, cells).effects);
  EXPECT_EQ(read_file_text(dir / "effects.csv"), half);
  cells[5].reset();
  // The last half alone (c at its second level, d = ab) is regular too.
  for (int c = 0; c < 4; ++c) cells[c].reset();
  for (int c = 4; c < 7; ++c) fill(c);
  EXPECT_FALSE(write_sweep_tables(dir.string(), d, cells).effects);
  fill(7);
  ASSERT_TRUE(write_sweep_tables(dir.string(), d, cells).effects);
  const std::string last = read_file_text(dir / "effects.csv");
  EXPECT_NE(last.find("\na,main,b:d,"), std::string::npos) << last;
  EXPECT_NE(last.find("\nc,fixed,high,"), std::string::npos) << last;
  for (int c = 0; c < 4; ++c) fill(c);
  ASSERT_TRUE(write_sweep_tables(dir.string(), d, cells).effects);
  const std::string whole = read_file_text(dir / "effects.csv");
  EXPECT_EQ(whole.find(",fixed,"), std::string::npos) << whole;
  EXPECT_NE(whole.find("\na:b,interaction,c:d,"), std::string::npos) << whole;
  EXPECT_TRUE(fs::exists(dir / "effects.png"));
  EXPECT_EQ(lines_of(read_file_text(dir / "sweep.csv")), 9);
  // sweep.md: a row per cell, the levels other than the first by name.
  const std::string md = read_file_text(dir / "sweep.md");
  EXPECT_NE(md.find("\n| 1 | none | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("\n| 8 | a=high, b=high, c=high, d=high | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find(" 0.700 |"), std::string::npos) << md;
  // sweep.html: the same rows, each met claim marked, a cell's gallery and
  // report linked where its experiment left them, and the effects figure.
  fs::create_directories(dir / "cells" / "cell-01" / "run" / "gallery");
  std::ofstream(dir / "cells" / "cell-01" / "run" / "gallery" / "index.html") << "<html></html>";
  std::ofstream(dir / "cells" / "cell-01" / "run" / "report.md") << "# report";
  write_sweep_tables(dir.string(), d, cells);
  const std::string html = read_file_text(dir / "sweep.html");
  EXPECT_EQ(html.substr(0, 15), "<!DOCTYPE html>");
  std::size_t rows = 0;
  for (std::size_t at = html.find("<tr><td>"); at != std::string::npos;
       at = html.find("<tr><td>", at + 1))
    ++rows;
  EXPECT_EQ(rows, 8u);
  EXPECT_NE(html.find("<tr><td>8</td><td class=\"levels\">a=high, b=high, c=high, d=high</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("href=\"cells/cell-01/run/gallery/index.html\">gallery</a> · <a "
                      "href=\"cells/cell-01/run/report.md\">report</a>"),
            std::string::npos)
      << html;
  EXPECT_EQ(html.find("cells/cell-02/run"), std::string::npos) << html;
  EXPECT_NE(html.find("<img class=\"effects\" src=\"effects.svg\""), std::string::npos);
  const std::size_t met_cells = [&] {
    std::size_t n = 0;
    for (std::size_t at = html.find("class=\"met\""); at != std::string::npos;
         at = html.find("class=\"met\"", at + 1))
      ++n;
    return n;
  }();
  std::size_t met_claims = 0;
  for (const auto& c : cells) met_claims += static_cast<std::size_t>(c->met_count());
  EXPECT_EQ(met_cells, met_claims);
  // Without effects (three cells: no regular part), no figure.
  for (int c = 3; c < 8; ++c) cells[c].reset();
  write_sweep_tables(dir.string(), d, cells);
  EXPECT_EQ(read_file_text(dir / "sweep.html").find("effects.svg"), std::string::npos);
  fs::remove_all(dir);
}

// A cell meeting the first `met` claims.
report::PaperClaims claims_meeting(int met) {
  report::PaperClaims c = claims_with(0);
  c.met.fill(false);
  for (int k = 0; k < met; ++k) c.met[k] = true;
  return c;
}

TEST(SweepTables, AWholeDesignPredictsTheLevelsItsMainEffectsFavour) {
  // 2^(4-1), d = abc. Claims met: 2 where a is high, 1 more where b is low;
  // c and d do nothing (claims_meeting: C1 to C3 in turn). Main effects a
  // +2, b -1: the prediction is a high,
  // b low, c and d at their first level (no effect), 1.5 + 1 + 0.5 = 3,
  // a combination (d low where a b c = -1 would make it high) that is no
  // cell of this fraction.
  const SweepDesign d = half_fraction_abcd();
  const fs::path dir = test::temp_path("tables-predicted");
  fs::create_directories(dir);
  std::vector<std::optional<report::PaperClaims>> cells(8);
  for (int c = 0; c < 8; ++c)
    cells[c] = claims_meeting((coded_level(d, c, 0) > 0 ? 2 : 0) + (coded_level(d, c, 1) < 0));
  for (int c = 0; c < 7; ++c) {
    std::vector<std::optional<report::PaperClaims>> some = cells;
    some[c].reset();
    write_sweep_tables(dir.string(), d, some);
    EXPECT_EQ(read_file_text(dir / "sweep.md").find("Predicted"), std::string::npos) << c;
  }
  write_sweep_tables(dir.string(), d, cells);
  const std::string md = read_file_text(dir / "sweep.md");
  EXPECT_NE(md.find("predict the most at a=high: 3.00 claims met by the additive model (the "
                    "cells' mean, 1.50,"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("No effect, so at the first level: c, d."), std::string::npos) << md;
  // Each claim's own model at those levels: C1 (met where a is high or b
  // low) 1.25, C2 (a high) 1, C3 (a high and b low) 0.75, the rest 0.
  EXPECT_NE(md.find("C1, C2, C3 expected (one half or more), C4, C5, C6, C7, C8 not."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("No cell of the design is that combination"), std::string::npos) << md;
  EXPECT_NE(md.find("micro3d sweep --design d.yaml --levels 'a=high' --scale quick --out DIR"),
            std::string::npos)
      << md;
  EXPECT_NE(read_file_text(dir / "sweep.html").find("<h2>Predicted best</h2>"), std::string::npos);
  // The levels as --levels gives them: that combination, in a plan of its own.
  SweepDesign given = d;
  plan_given_cells(given, {"a=high", "base", "b=high,d=high"});
  ASSERT_EQ(given.cells.size(), 3u);
  EXPECT_EQ(given.cells[0], (std::vector<int>{1, 0, 0, 0}));
  EXPECT_EQ(given.cells[1], (std::vector<int>{0, 0, 0, 0}));
  EXPECT_EQ(given.cells[2], (std::vector<int>{0, 1, 0, 1}));
  EXPECT_EQ(levels_of(given, given.cells[2], ","), "b=high,d=high");
  EXPECT_EQ(given.kind, DesignKind::kGiven);
  // Given cells estimate nothing, whatever they are.
  write_sweep_tables(dir.string(), given, {cells[0], cells[1], cells[2]});
  EXPECT_FALSE(fs::exists(dir / "effects.csv"));
  EXPECT_EQ(read_file_text(dir / "sweep.md").find("Predicted"), std::string::npos);
  for (const char* bad : {"a=top", "e=high", "a=high,a=low", "a", "a=high,"}) {
    SweepDesign b = d;
    EXPECT_THROW(plan_given_cells(b, {bad}), InputError) << bad;
  }
  EXPECT_NE(message_of("d.yaml", design_text("design: {kind: given}\n")).find("--levels"),
            std::string::npos);
  fs::remove_all(dir);
}

// A generation file of a run directory: rank-0 rows with these objectives.
void write_generation(const fs::path& run, const std::vector<std::pair<double, double>>& front) {
  fs::create_directories(run / "population");
  std::ofstream out(run / "population" / "gen-074.csv");
  out << "id,rank,crowding,damage_done,survival,chromosome\n";
  int id = 0;
  for (const auto& [d, s] : front) out << id++ << ",0,1," << d << "," << s << ",0101\n";
  out << id << ",1,1,0,0,0101\n";  // not in the front
}

void write_stats(const fs::path& dir, double train_dd, double train_sv, double rand_dd,
                 double rand_sv, double r0_dd, double r0_sv, double rl_dd, double rl_sv) {
  fs::create_directories(dir / "stats");
  auto stats = [](double d, double s) {
    return "{\"count\": 10, \"damage_done\": {\"mean\": " + std::to_string(d) +
           ", \"std\": 0}, \"survival\": {\"mean\": " + std::to_string(s) + ", \"std\": 0}}";
  };
  std::ofstream(dir / "stats" / "evaluations.json")
      << "{\"random_training\": " << stats(train_dd, train_sv)
      << ", \"random_random\": " << stats(rand_dd, rand_sv) << ", \"R0\": " << stats(r0_dd, r0_sv)
      << ", \"Rlast\": " << stats(rl_dd, rl_sv) << "}\n";
}

TEST(PaperClaims, EachClaimIsMetOnlyWhenItsTargetIs) {
  const fs::path dir = test::temp_path("claims");
  // The paper's own figures: every claim met.
  write_generation(dir / "runs" / "vultures-baseline-seed-01",
                   {{0.3, 1.0}, {0.6, 0.9}, {0.9, 0.6}});
  write_generation(dir / "runs" / "zealots-seed-01", {{0.0, 1.0}, {0.5, 0.7}});
  fs::create_directories(dir / "fronts");
  {
    std::ofstream out(dir / "fronts" / "Plast.csv");
    out << "id,rank,crowding,damage_done,survival,chromosome\n";
    out << "1,0,1,0.87,1.0,01\n2,0,1,0.95,0.6,01\n3,0,1,0.99,0.32,01\n";
  }
  write_stats(dir, 0.05, 0.95, 0.4, 0.7, 0.4, 0.5, 0.55, 0.9);
  report::PaperClaims c = report::score_paper_claims(dir.string(), 30, 3);
  EXPECT_EQ(c.met_count(), 8);
  // R_last - R0: (0.15 x 30, 0.4 x 3) = (4.5 zealots, 1.2 vultures).
  EXPECT_NEAR(c.figures[11].value, 4.5, 1e-9);
  EXPECT_NEAR(c.figures[12].value, 1.2, 1e-9);

  // A zealot run that kills every vulture breaks C8 alone.
  write_generation(dir / "runs" / "zealots-seed-01", {{0.0, 1.0}, {1.0, 0.7}});
  c = report::score_paper_claims(dir.string(), 30, 3);
  EXPECT_FALSE(c.met[7]);
  EXPECT_EQ(c.met_count(), 7);
  // Random chromosomes that stand and are caught break C4 and C5.
  write_stats(dir, 0.08, 0.33, 0.19, 0.27, 0.4, 0.5, 0.55, 0.9);
  c = report::score_paper_claims(dir.string(), 30, 3);
  EXPECT_FALSE(c.met[3]);
  EXPECT_FALSE(c.met[4]);
  // The baseline chain's first run is vultures-seed-01; a one-point front
  // there breaks C1.
  fs::remove_all(dir / "runs" / "vultures-baseline-seed-01");
  write_generation(dir / "runs" / "vultures-seed-01", {{1.0, 1.0}});
  c = report::score_paper_claims(dir.string(), 30, 3);
  EXPECT_FALSE(c.met[0]);
  EXPECT_EQ(c.figures[0].value, 1);
  // Round trip through claims.json.
  const report::PaperClaims back =
      report::paper_claims_from_json(report::paper_claims_json(c), "claims.json");
  EXPECT_EQ(back.met, c.met);
  EXPECT_EQ(back.figures.size(), c.figures.size());
  fs::remove_all(dir);
}

}  // namespace
TEST(PaperClaims, RandomChromosomesAloneScoreC4AndC5ByTheSameTests) {
  auto stats = [](double d, double s) {
    report::ObjectiveStats o;
    o.count = 10;
    o.mean[0] = d;
    o.mean[1] = s;
    return o;
  };
  // Fleeing on the training maps, near the centre on random scenarios.
  report::PaperClaims c =
      report::score_random_chromosome_claims(stats(0.15, 0.8), stats(0.4, 0.61));
  EXPECT_EQ(c.met_count(), 2);
  EXPECT_EQ(std::count(c.measured.begin(), c.measured.end(), true), 2);
  EXPECT_TRUE(c.measured[3] && c.measured[4]);
  ASSERT_EQ(c.figures.size(), 4u);
  EXPECT_EQ(c.figures[0].name, "c4_damage");
  EXPECT_EQ(c.figures[3].value, 0.61);
  // Just past each threshold: not met.
  c = report::score_random_chromosome_claims(stats(0.151, 0.8), stats(0.4, 0.6));
  EXPECT_FALSE(c.met[3]);
  EXPECT_FALSE(c.met[4]);
  c = report::score_random_chromosome_claims(stats(0.1, 0.79), stats(0.4, 0.7));
  EXPECT_FALSE(c.met[3]);
  EXPECT_TRUE(c.met[4]);
  // claims.json holds the measured claims only, and reads back as such.
  const nlohmann::json j = report::paper_claims_json(c);
  EXPECT_FALSE(j.at("met").contains("C1"));
  EXPECT_EQ(j.at("figures").size(), 4u);
  const report::PaperClaims back = report::paper_claims_from_json(j, "claims.json");
  EXPECT_EQ(back.measured, c.measured);
  EXPECT_EQ(back.met, c.met);
  EXPECT_EQ(back.figures.size(), 4u);
  EXPECT_EQ(report::figure_claim("c7_vultures"), 6);
}

TEST(SweepTables, ARandomChromosomeSweepHasTheColumnsOfC4AndC5Only) {
  const SweepDesign d =
      parse_sweep_design("d.yaml",
                         "sweep: {experiment: random-chromosomes, scale: quick}\n"
                         "factors:\n  a: {levels: {low: , high: {world.yaml: {x: 1}}}}\n"
                         "design: {kind: full}\n");
  EXPECT_EQ(d.pipeline, SweepPipeline::kRandomChromosomes);
  EXPECT_EQ(sweep_response_names(d.pipeline),
            (std::vector<std::string>{"claims_met", "C4", "C5", "c4_damage", "c4_survival",
                                      "c5_damage", "c5_survival"}));
  const fs::path dir = test::temp_path("random-tables");
  fs::create_directories(dir);
  report::ObjectiveStats flee, centre;
  flee.mean[0] = 0.1;
  flee.mean[1] = 0.9;
  centre.mean[0] = 0.4;
  centre.mean[1] = 0.7;
  std::vector<std::optional<report::PaperClaims>> cells(2);
  cells[0] = report::score_random_chromosome_claims(flee, centre);
  cells[1] = report::score_random_chromosome_claims(centre, flee);
  write_sweep_tables(dir.string(), d, cells);
  const std::string csv = read_file_text(dir / "sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "cell,a,claims_met,C4,C5,c4_damage,c4_survival,c5_damage,c5_survival");
  EXPECT_NE(csv.find("\ncell-01,low,2,1,1,0.1,0.9,0.4,0.7"), std::string::npos) << csv;
  // A cell scored on other claims than the design's pipeline is refused.
  cells[1] = claims_with(0.9);
  EXPECT_THROW(write_sweep_tables(dir.string(), d, cells), InputError);
  fs::remove_all(dir);
}

}  // namespace micro3d
