// micro3d sweep as a user runs it: a small design at the quick scale, run,
// resumed, run cell by cell, and refused when its design or its base
// configuration changed or an edit is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "base/csv_table.hpp"
#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"

namespace {

using namespace micro3d::test;
namespace fs = std::filesystem;

// Two readings at the quick scale, full factorial: four cells.
const char* kDesign =
    "sweep: {description: two readings, experiment: paper, scale: quick}\n"
    "factors:\n"
    "  targeting:\n"
    "    levels:\n"
    "      nearest:\n"
    "      closest-ever:\n"
    "        world.yaml: {weapons.targeting: closest-ever}\n"
    "  zealots:\n"
    "    description: 25 zealots in clump-vs-clump\n"
    "    levels:\n"
    "      thirty:\n"
    "      twenty-five:\n"
    "        scenarios.yaml: {scenarios.clump-vs-clump.groups.1.count: 25}\n"
    "design: {kind: full}\n";

std::string write_design(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

int rows(const std::string& csv) {
  return lines(csv) - 1;
}

TEST(SweepCli, RunsEveryCellScoresTheClaimsAndResumesWithoutRedoingOne) {
  const std::string design = write_design("design.yaml", kDesign);
  const std::string out = temp_path("sweep");
  const std::string command = "sweep --quiet --design " + design + " --out " + out;
  const CommandResult first = run(command);
  ASSERT_EQ(first.code, 0) << first.err;
  const fs::path d(out);
  const std::string csv = slurp(d / "sweep.csv");
  EXPECT_EQ(rows(csv), 4);
  EXPECT_EQ(csv.rfind("cell,targeting,zealots,claims_met,C1,", 0), 0u) << csv;
  EXPECT_NE(csv.find("cell-04,closest-ever,twenty-five,"), std::string::npos) << csv;
  for (const char* f : {"effects.csv", "effects.png", "effects.svg", "sweep.json"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  // Main effects, and the one interaction.
  const std::string effects = slurp(d / "effects.csv");
  EXPECT_EQ(rows(effects), 3) << effects;
  EXPECT_NE(effects.find("\ntargeting:zealots,interaction,"), std::string::npos) << effects;
  // Each cell is an experiment directory made from its own configuration.
  EXPECT_NE(slurp(d / "cells/cell-04/config/scenarios.yaml").find("count: 25"), std::string::npos);
  EXPECT_NE(slurp(d / "cells/cell-02/config/world.yaml").find("targeting: closest-ever"),
            std::string::npos);
  EXPECT_EQ(slurp(d / "cells/cell-01/config/world.yaml"),
            slurp(fs::path(MICRO3D_TEST_CONFIG_DIR) / "world.yaml"));
  EXPECT_TRUE(fs::exists(d / "cells/cell-03/run/stats/evaluations.json"));
  EXPECT_TRUE(fs::exists(d / "cells/cell-03/run/replays/index.json"));

  // Again: nothing is run twice, and the tables are the same.
  const auto stamp = fs::last_write_time(d / "cells/cell-02/claims.json");
  const CommandResult again = run(command);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(fs::last_write_time(d / "cells/cell-02/claims.json"), stamp);
  EXPECT_EQ(slurp(d / "sweep.csv"), csv);

  // Another design under the same directory is refused, naming sweep.json.
  const std::string other = write_design("other.yaml", std::string(kDesign) + "# edited\n");
  expect_bad_input("sweep --quiet --design " + other + " --out " + out, "sweep.json");
  fs::remove_all(out);
}

// The same two readings, scored on random chromosomes alone.
TEST(SweepCli, ARandomChromosomeSweepScoresC4AndC5AsEvaluateDoes) {
  std::string text = kDesign;
  text.replace(text.find("experiment: paper"), 17, "experiment: random-chromosomes");
  const std::string design = write_design("design-random.yaml", text);
  const std::string out = temp_path("sweep-random");
  const CommandResult r = run("sweep --quiet --design " + design + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path d(out);
  const std::string csv = slurp(d / "sweep.csv");
  EXPECT_EQ(rows(csv), 4);
  EXPECT_EQ(csv.rfind("cell,targeting,zealots,claims_met,C4,C5,c4_damage,", 0), 0u) << csv;
  EXPECT_TRUE(fs::exists(d / "effects.csv"));
  EXPECT_FALSE(fs::exists(d / "cells/cell-02/run"));  // nothing evolved
  // Cell 2 (closest-ever targeting): the quick scale's 40 random chromosomes
  // of the statistics seed, exactly as `micro3d evaluate` scores them.
  const std::string config = (d / "cells/cell-02/config").string();
  const CommandResult e =
      run("evaluate --random 40 --seed 2026 --scenarios training --json --config-dir " + config +
          " --experiment " + config + "/experiments/quick.yaml");
  ASSERT_EQ(e.code, 0) << e.err;
  const nlohmann::json stats = nlohmann::json::parse(e.out);
  const nlohmann::json claims = nlohmann::json::parse(slurp(d / "cells/cell-02/claims.json"));
  EXPECT_EQ(claims.at("figures").at("c4_damage").get<double>(),
            stats.at("damage_done").at("mean").get<double>());
  EXPECT_EQ(claims.at("figures").at("c4_survival").get<double>(),
            stats.at("survival").at("mean").get<double>());
  EXPECT_FALSE(claims.at("met").contains("C1"));
  // The paper design's cells on random chromosomes, by the option, give the
  // same cells; the option is part of the sweep's identity.
  const std::string paper_design = write_design("design-paper.yaml", kDesign);
  const std::string out2 = temp_path("sweep-random-option");
  const CommandResult o = run("sweep --quiet --experiment random-chromosomes --design " +
                              paper_design + " --out " + out2);
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(slurp(fs::path(out2) / "cells/cell-02/claims.json").substr(0, 200),
            slurp(d / "cells/cell-02/claims.json").substr(0, 200));
  expect_bad_input("sweep --quiet --design " + paper_design + " --out " + out2, "sweep.json");
  fs::remove_all(out);
  fs::remove_all(out2);
}

// The same two readings one at a time: the base and each reading alone,
// each cell the full factorial's cell of the same levels, and effects.csv
// each reading's cell minus the base's.
TEST(SweepCli, OneAtATimeAndGivenCellsAreTheFactorialsOwnCells) {
  std::string text = kDesign;
  text.replace(text.find("experiment: paper"), 17, "experiment: random-chromosomes");
  const std::string design = write_design("design-oat.yaml", text);
  const std::string full = temp_path("sweep-oat-full"), oat = temp_path("sweep-oat");
  ASSERT_EQ(run("sweep --quiet --design " + design + " --out " + full).code, 0);
  const CommandResult r =
      run("sweep --quiet --plan one-at-a-time --design " + design + " --out " + oat);
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path d(oat), f(full);
  EXPECT_EQ(rows(slurp(d / "sweep.csv")), 3);
  // One-at-a-time cell 2 is targeting alone (the factorial's cell 2), cell 3
  // the 25 zealots alone (the factorial's cell 3).
  for (const char* cell : {"cell-01", "cell-02", "cell-03"}) {
    const nlohmann::json a = nlohmann::json::parse(slurp(d / "cells" / cell / "claims.json"));
    const nlohmann::json b = nlohmann::json::parse(slurp(f / "cells" / cell / "claims.json"));
    EXPECT_EQ(a.at("figures"), b.at("figures")) << cell;
  }
  const nlohmann::json base = nlohmann::json::parse(slurp(d / "cells/cell-01/claims.json"));
  const nlohmann::json t25 = nlohmann::json::parse(slurp(d / "cells/cell-03/claims.json"));
  const std::string effects = slurp(d / "effects.csv");
  EXPECT_EQ(rows(effects), 2) << effects;
  const std::size_t at = effects.find("\nzealots=twenty-five,one-at-a-time,,");
  ASSERT_NE(at, std::string::npos) << effects;
  // Columns: term, kind, aliases, claims_met, C4, C5, c4_damage, ...
  const std::string line = effects.substr(at + 1, effects.find('\n', at + 1) - at - 1);
  const std::vector<std::string> cols = micro3d::split_csv_line(line);
  ASSERT_GE(cols.size(), 7u);
  EXPECT_DOUBLE_EQ(std::stod(cols[6]), t25.at("figures").at("c4_damage").get<double>() -
                                           base.at("figures").at("c4_damage").get<double>());
  // The plan is part of the sweep's identity.
  expect_bad_input("sweep --quiet --design " + design + " --out " + oat, "one-at-a-time");

  // A finished factorial names the combination its main effects favour and
  // the command that runs it; given levels run as a sweep of their own, and
  // a cell there is the factorial's cell of the same levels.
  const std::string md = slurp(f / "sweep.md");
  EXPECT_NE(md.find("\n## Predicted best\n"), std::string::npos) << md;
  EXPECT_NE(md.find("micro3d sweep --design " + design + " --levels '"), std::string::npos) << md;
  EXPECT_NE(md.find(" is that combination; it met "), std::string::npos) << md;  // a full factorial
  const std::string given = temp_path("sweep-given");
  const std::string command = "sweep --quiet --design " + design + " --out " + given;
  const CommandResult g = run(command + " --levels zealots=twenty-five --levels base");
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_EQ(rows(slurp(fs::path(given) / "sweep.csv")), 2);
  EXPECT_FALSE(fs::exists(fs::path(given) / "effects.csv"));
  const nlohmann::json t25_given =
      nlohmann::json::parse(slurp(fs::path(given) / "cells/cell-01/claims.json"));
  EXPECT_EQ(t25_given.at("figures"), t25.at("figures"));
  const nlohmann::json base_given =
      nlohmann::json::parse(slurp(fs::path(given) / "cells/cell-02/claims.json"));
  EXPECT_EQ(base_given.at("figures"), base.at("figures"));
  // The given levels are the sweep's identity; bad ones are one line each.
  expect_bad_input(command + " --levels targeting=closest-ever", "--levels");
  expect_bad_input(command + "-x --levels zealots=twenty", "has no level 'twenty'");
  expect_bad_input(command + "-x --levels speed=top", "has no factor 'speed'");
  expect_bad_input(command + "-x --levels zealots", "expected factor=level");
  expect_bad_input(command + "-x --levels base --levels base", "given before");
  expect_bad_input(command + "-x --plan full --levels base", "--plan and --levels");
  fs::remove_all(full);
  fs::remove_all(oat);
  fs::remove_all(given);
}

TEST(SweepCli, CellsRunOneByOneAndTheTablesWaitForTheLast) {
  const std::string design = write_design("design-cells.yaml", kDesign);
  const std::string out = temp_path("sweep-cells");
  const std::string command = "sweep --quiet --design " + design + " --out " + out;
  // Not quiet: the cell's start, a line for each stage of its experiment
  // as it ends (a long cell shows where it is), and its end.
  const CommandResult one = run(command.substr(0, command.find(" --quiet")) +
                                command.substr(command.find(" --quiet") + 8) + " --cells 3");
  ASSERT_EQ(one.code, 0) << one.err;
  for (const char* line : {"sweep: cell 3/4 (zealots=twenty-five): running\n",
                           "sweep: cell 3/4: run vultures-seed-01 (",
                           "sweep: cell 3/4: statistics (", "sweep: cell 3/4: report ("})
    EXPECT_NE(one.err.find(line), std::string::npos) << line << "\n" << one.err;
  EXPECT_LT(one.err.find("cell 3/4: run vultures-seed-01"), one.err.find("cell 3/4: statistics"));
  EXPECT_EQ(one.err.find("experiment:"), std::string::npos) << one.err;  // that is --verbose
  const fs::path d(out);
  EXPECT_TRUE(fs::exists(d / "cells/cell-03/claims.json"));
  EXPECT_FALSE(fs::exists(d / "cells/cell-01/claims.json"));
  EXPECT_EQ(rows(slurp(d / "sweep.csv")), 1);
  EXPECT_FALSE(fs::exists(d / "effects.csv"));  // a fraction of the design estimates nothing
  const CommandResult summary = run(command + " --summarise");
  ASSERT_EQ(summary.code, 0) << summary.err;
  EXPECT_FALSE(fs::exists(d / "cells/cell-01"));
  expect_bad_input(command + " --cells 5", "--cells");
  expect_bad_input(command + " --cells 2-x", "--cells");

  // A sweep's results travel without its experiments: sweep.json and the
  // finished cells' claims.json, copied elsewhere (another machine, a
  // repository), resume there. The finished cell is not run again (its
  // config/ is rewritten from the design, no run/ appears) and the tables
  // are the same bytes.
  const fs::path moved(temp_path("sweep-cells-moved"));
  fs::remove_all(moved);
  fs::create_directories(moved / "cells/cell-03");
  fs::copy_file(d / "sweep.json", moved / "sweep.json");
  fs::copy_file(d / "cells/cell-03/claims.json", moved / "cells/cell-03/claims.json");
  const std::string there = "sweep --quiet --design " + design + " --out " + moved.string();
  const CommandResult resumed = run(there + " --cells 3");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_FALSE(fs::exists(moved / "cells/cell-03/run"));
  EXPECT_EQ(slurp(moved / "cells/cell-03/config/world.yaml"),
            slurp(d / "cells/cell-03/config/world.yaml"));
  EXPECT_EQ(slurp(moved / "sweep.csv"), slurp(d / "sweep.csv"));
  fs::remove_all(out);
  fs::remove_all(moved);
}

TEST(SweepCli, AChangedBaseConfigurationIsRefusedNamingTheFile) {
  const std::string config = temp_path("sweep-config");
  fs::copy(MICRO3D_TEST_CONFIG_DIR, config,
           fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  const std::string design = write_design("design-base.yaml", kDesign);
  const std::string out = temp_path("sweep-base");
  const std::string command =
      "sweep --quiet --design " + design + " --out " + out + " --config-dir " + config;
  ASSERT_EQ(run(command + " --cells 1").code, 0);
  {
    std::ofstream units(fs::path(config) / "units.yaml", std::ios::app);
    units << "# an edit\n";
  }
  expect_bad_input(command, "units.yaml");
  fs::remove_all(out);
  fs::remove_all(config);
}

TEST(SweepCli, AWrongEditStopsTheSweepBeforeAnythingRuns) {
  std::string text = kDesign;
  text.replace(text.find("weapons.targeting"), 17, "weapons.targetting");
  const std::string design = write_design("design-typo.yaml", text);
  const std::string out = temp_path("sweep-typo");
  // The loaders reject the new key in the cell's world.yaml, and the message
  // says which cell and which design made it.
  expect_bad_input("sweep --quiet --design " + design + " --out " + out, "targetting");
  EXPECT_FALSE(fs::exists(fs::path(out) / "sweep.json"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "cells"));
  text = kDesign;
  text.replace(text.find("scenarios.clump-vs-clump"), 24, "scenarios.clump-vs-clomp");
  const std::string missing = write_design("design-missing.yaml", text);
  expect_bad_input("sweep --quiet --design " + missing + " --out " + out,
                   "has no key 'scenarios.clump-vs-clomp'");
  expect_bad_input("sweep --quiet --design " + missing, "--out");
  fs::remove_all(out);
}

}  // namespace
