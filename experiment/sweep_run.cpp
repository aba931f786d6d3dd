#include "experiment/sweep_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"
#include "base/input_error.hpp"
#include "base/yaml_reader.hpp"
#include "experiment/paper_experiment.hpp"
#include "experiment/paper_statistics_stage.hpp"
#include "experiment/sweep_config.hpp"
#include "experiment/sweep_design.hpp"
#include "experiment/sweep_tables.hpp"
#include "loaders/experiment_spec.hpp"
#include "loaders/sim_config.hpp"
#include "nsga2/parallel.hpp"
#include "report/paper_claims.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

void say(const SweepOptions& o, const std::string& line) {
  if (!o.quiet) std::fprintf(stderr, "sweep: %s\n", line.c_str());
}

nlohmann::json files_json(const ConfigFiles& files) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, text] : files) j[name] = text;
  return j;
}

// DIR/sweep.json: created on the first run, checked on every later one.
void settle_sweep_identity(const SweepOptions& o, const SweepDesign& design,
                           const ConfigFiles& base, const std::string& base_dir) {
  const fs::path file = fs::path(o.out) / "sweep.json";
  if (!fs::exists(file)) {
    const nlohmann::json j = {
        {"design_file", design.file},
        {"design", design.text},
        {"experiment", std::string(name_of(kSweepPipelineNames, design.pipeline))},
        {"scale", design.scale},
        {"plan", std::string(name_of(kDesignKindNames, design.kind))},
        {"cells", design.cells},
        {"config_dir", base_dir},
        {"config", files_json(base)}};
    fs::create_directories(o.out);
    write_file_atomically(file.string(), j.dump(1) + "\n");
    return;
  }
  nlohmann::json j;
  ConfigFiles recorded;
  try {
    j = nlohmann::json::parse(read_text_file(file.string()));
    for (const auto& [name, text] : j.at("config").items())
      recorded[name] = text.get<std::string>();
    if (j.at("design").get<std::string>() != design.text)
      throw InputError(file.string() + ": this sweep was made from a design (" +
                       j.at("design_file").get<std::string>() + ") other than " + design.file +
                       " as it is now; use another --out, or the design it was made from");
    // Sweeps made before `experiment` was recorded ran their design's own.
    const std::string ran =
        j.value("experiment", std::string(name_of(kSweepPipelineNames, SweepPipeline::kPaper)));
    if (ran != name_of(kSweepPipelineNames, design.pipeline))
      throw InputError(file.string() + ": this sweep's cells run experiment " + ran + ", not " +
                       std::string(name_of(kSweepPipelineNames, design.pipeline)) +
                       "; use another --out");
    // Sweeps made before `plan` was recorded ran their design's own.
    const std::string plan =
        j.value("plan", std::string(name_of(kDesignKindNames, design.declared)));
    if (plan != name_of(kDesignKindNames, design.kind))
      throw InputError(file.string() + ": this sweep's cells are a " + plan + " plan, not " +
                       std::string(name_of(kDesignKindNames, design.kind)) + "; use another --out");
    // Sweeps made before `cells` was recorded had their plan's cells.
    if (j.contains("cells") && j.at("cells").get<std::vector<std::vector<int>>>() != design.cells)
      throw InputError(file.string() + ": this sweep's cells are other levels than these" +
                       (design.kind == DesignKind::kGiven ? " --levels" : "") +
                       "; use another --out");
    const std::string scale = j.value("scale", design.scale);
    if (scale != design.scale)
      throw InputError(file.string() + ": this sweep's cells run at scale " + scale + ", not " +
                       design.scale + "; use another --out");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  const std::string changed = first_difference(recorded, base);
  if (!changed.empty())
    throw InputError(file.string() + ": the base configuration's " + changed +
                     " differs from the one this sweep was made from (" +
                     j.at("config_dir").get<std::string>() + "); use another --out");
}

std::string plan_text(const SweepDesign& d) {
  switch (d.kind) {
    case DesignKind::kFractional:
      return ", resolution " + std::to_string(d.resolution);
    case DesignKind::kFull:
      return ", full factorial";
    case DesignKind::kOneAtATime:
      return ", one factor at a time";
    case DesignKind::kGiven:
      return ", given cells";
  }
  return "";
}

std::string levels_text(const SweepDesign& d, int cell) {
  const std::string s = levels_of(d, d.cells[cell]);
  return s.empty() ? "every factor at its first level" : s;
}

// A `paper` cell: the whole experiment (resumed by the experiment itself),
// whose report stage scores the claims (report/paper_claims).
report::PaperClaims paper_cell_claims(const SweepOptions& o, const SweepDesign& d,
                                      const fs::path& dir, const fs::path& config,
                                      const std::string& head) {
  PaperExperimentOptions e;
  e.out = (dir / "run").string();
  e.scale = d.scale;
  e.config_dir = config.string();
  e.threads = o.threads;
  e.quiet = o.quiet || !o.verbose;
  e.no_videos = true;
  // A cell runs for minutes to hours: without --verbose, a line for each of
  // its experiment's stages as it ends, so a log shows where the cell is.
  if (!o.quiet && !o.verbose)
    e.on_stage = [&o, &head](const StageRecord& r) {
      if (r.status == StageStatus::kDone) return;
      char buf[64];
      std::snprintf(buf, sizeof buf, " (%.1f s%s)", r.seconds,
                    r.status == StageStatus::kStopped ? ", stopped" : "");
      say(o, head + ": " + r.name + buf);
    };
  run_paper_experiment(e);
  const std::string experiment_claims = (fs::path(e.out) / "claims.json").string();
  return report::paper_claims_from_json(nlohmann::json::parse(read_text_file(experiment_claims)),
                                        experiment_claims);
}

// A `random-chromosomes` cell: the scale's random chromosomes alone, as the
// experiment's statistics stage scores them; C4 and C5.
report::PaperClaims random_cell_claims(const SweepOptions& o, const SweepDesign& d,
                                       const fs::path& config) {
  const SimConfig sim = load_sim_config(config.string());
  const PaperSettings settings = load_paper_settings((config / "experiments/paper.yaml").string());
  const PaperScale& scale = find_paper_scale(settings, d.scale);
  const ExperimentSpec e = load_experiment(scale.experiment_file);
  StageWork uncounted;  // a cell keeps no timing record
  const RandomChromosomeStats s = random_chromosome_stats(
      sim, e, settings, scale, o.threads > 0 ? o.threads : default_thread_count(), uncounted,
      StatisticsOptions{!o.quiet, {}});
  return report::score_random_chromosome_claims(s.training, s.random);
}

// One cell: its configuration (written once, then checked), then what its
// pipeline measures.
void run_cell(const SweepOptions& o, const SweepDesign& d, int cell, const ConfigFiles& base) {
  const fs::path dir = fs::path(o.out) / "cells" / cell_name(cell);
  const fs::path claims_file = dir / "claims.json";
  const ConfigFiles files = cell_config(d, cell, base);
  const fs::path config = dir / "config";
  if (fs::exists(config)) {
    const std::string changed = first_difference(read_config_files(config.string()), files);
    if (!changed.empty())
      throw InputError((config / changed).string() +
                       ": differs from what the design gives this cell; use another --out");
  } else {
    // Written whole under a temporary name, then renamed: a killed sweep
    // never leaves half a configuration that a resume would then trust.
    const fs::path tmp = dir / "config.tmp";
    fs::remove_all(tmp);
    write_config_files(tmp.string(), files);
    fs::rename(tmp, config);
  }
  if (fs::exists(claims_file)) return;
  const std::string name =
      "cell " + std::to_string(cell + 1) + "/" + std::to_string(d.cells.size());
  const std::string head = name + " (" + levels_text(d, cell) + ")";
  say(o, head + ": running");
  const auto start = std::chrono::steady_clock::now();
  const report::PaperClaims claims = d.pipeline == SweepPipeline::kPaper
                                         ? paper_cell_claims(o, d, dir, config, name)
                                         : random_cell_claims(o, d, config);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json j = report::paper_claims_json(claims);
  j["seconds"] = seconds;
  write_file_atomically(claims_file.string(), j.dump(1) + "\n");
  char buf[96];
  const long measured = std::count(claims.measured.begin(), claims.measured.end(), true);
  std::snprintf(buf, sizeof buf, ": %d of %ld claims met (%.0f s)", claims.met_count(), measured,
                seconds);
  say(o, head + buf);
}

// The finished cells' claims, by cell (absent cells: std::nullopt).
std::vector<std::optional<report::PaperClaims>> read_cells(const SweepOptions& o,
                                                           const SweepDesign& d) {
  std::vector<std::optional<report::PaperClaims>> out(d.cells.size());
  for (std::size_t c = 0; c < d.cells.size(); ++c) {
    const fs::path f = fs::path(o.out) / "cells" / cell_name(static_cast<int>(c)) / "claims.json";
    if (!fs::exists(f)) continue;
    try {
      out[c] = report::paper_claims_from_json(nlohmann::json::parse(read_text_file(f.string())),
                                              f.string());
    } catch (const nlohmann::json::exception& e) {
      throw InputError(f.string() + ": " + e.what());
    }
  }
  return out;
}

// Every cell's configuration is built and loaded before the first long
// experiment starts (and before sweep.json exists), so an edit that the
// loaders reject stops the sweep at once, naming the file and key.
void check_cells(const SweepOptions& o, const SweepDesign& d, const ConfigFiles& base) {
  // One folder per process: the tasks of a job array check at the same time.
  const fs::path tmp = fs::path(o.out) / (".check-" + std::to_string(::getpid()));
  for (std::size_t c = 0; c < d.cells.size(); ++c) {
    fs::remove_all(tmp);
    const fs::path config = tmp / cell_name(static_cast<int>(c));
    write_config_files(config.string(), cell_config(d, static_cast<int>(c), base));
    try {
      const SimConfig sim = load_sim_config(config.string());
      find_scenario(sim, "random");
      const PaperSettings settings =
          load_paper_settings(config.string() + "/experiments/paper.yaml");
      load_experiment(find_paper_scale(settings, d.scale).experiment_file);
    } catch (const InputError& e) {
      fs::remove_all(tmp);
      throw InputError(std::string(e.what()) + " (the configuration of " +
                       cell_name(static_cast<int>(c)) + ", made by " + d.file + ")");
    }
  }
  fs::remove_all(tmp);
}

}  // namespace

void run_sweep(const SweepOptions& o) {
  SweepDesign design = load_sweep_design(o.design);
  if (o.pipeline) design.pipeline = *o.pipeline;
  if (!o.scale.empty()) design.scale = o.scale;
  if (o.plan && !o.levels.empty())
    throw InputError("--plan and --levels: the given cells are a plan of their own");
  if (o.plan) replan_sweep_design(design, *o.plan);
  if (!o.levels.empty()) plan_given_cells(design, o.levels);
  const std::string base_dir = resolve_config_dir(o.config_dir);
  const ConfigFiles base = read_config_files(base_dir);
  for (const int c : o.cells)
    if (c < 0 || c >= static_cast<int>(design.cells.size()))
      throw InputError("--cells: the design has cells 1 to " + std::to_string(design.cells.size()));
  check_cells(o, design, base);
  settle_sweep_identity(o, design, base, base_dir);
  say(o, std::to_string(design.cells.size()) + " cells of " +
             std::to_string(design.factors.size()) + " factors" + plan_text(design) + ", scale " +
             design.scale + ", experiment " +
             std::string(name_of(kSweepPipelineNames, design.pipeline)));
  if (!o.summarise_only) {
    std::vector<int> cells = o.cells;
    if (cells.empty())
      for (std::size_t c = 0; c < design.cells.size(); ++c) cells.push_back(static_cast<int>(c));
    for (const int c : cells) {
      run_cell(o, design, c, base);
      write_sweep_tables(o.out, design, read_cells(o, design));
    }
  }
  const SweepSummary summary = write_sweep_tables(o.out, design, read_cells(o, design));
  say(o, std::to_string(summary.finished) + " of " + std::to_string(design.cells.size()) +
             " cells finished; " + (fs::path(o.out) / "sweep.csv").string() +
             (summary.effects
                  ? ", effects.csv, effects.png"
                  : " (effects once every cell, or a regular part of the design, is done)"));
}

}  // namespace micro3d
