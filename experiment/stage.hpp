#pragma once
// A stage of `micro3d experiment paper` declares the files it reads and the
// files it writes, and one rule decides whether it is already done, make's:
// every output exists and none is older than any input. Every output is
// written atomically, so a file that exists is whole; a stage that runs
// writes all its outputs afresh, so afterwards it is done. Resuming is
// running the stages again: the done ones are skipped, the rest continue
// (an evolution run from its checkpoint, the replays keeping those already
// recorded).
//
// A stage's work counts what it did (StageWork) for the experiment's timing
// record, DIR/stats/stages.json (experiment/stage_log.hpp).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "base/enum_names.hpp"

namespace micro3d {

// What a stage is, for the table of where an experiment's time goes.
enum class StageKind {
  kEvolution,    // an NSGA-II run
  kCoevolution,  // a co-evolution run
  kFiles,        // files from files: fronts, generated experiments
  kStatistics,   // random chromosomes, P0 and P_last scored
  kMeasures,     // a co-evolution run's progress measures
  kRobustness,   // the co-evolution's controllers against fixed opponents
  kFigures,      // SVG and PNG figures
  kReplays,      // skirmishes recorded
  kVideo,        // a micro3d-render video
  kPathFigure,   // a micro3d-render path figure
  kReport,
  kGallery,
};
inline constexpr EnumNames<StageKind, 12> kStageKindNames{{
    {StageKind::kEvolution, "evolution"},
    {StageKind::kCoevolution, "coevolution"},
    {StageKind::kFiles, "files"},
    {StageKind::kStatistics, "statistics"},
    {StageKind::kMeasures, "measures"},
    {StageKind::kRobustness, "robustness"},
    {StageKind::kFigures, "figures"},
    {StageKind::kReplays, "replays"},
    {StageKind::kVideo, "video"},
    {StageKind::kPathFigure, "path-figure"},
    {StageKind::kReport, "report"},
    {StageKind::kGallery, "gallery"},
}};

// The things a stage's work counts. Skirmishes are counted where they are
// played (a cached evaluation is not one), by what they are for.
enum class Work {
  kEvolutionSkirmishes,         // NSGA-II's evaluations, genomes times scenarios
  kCoevolutionSkirmishes,       // co-evolution's games
  kRandomChromosomeSkirmishes,  // the statistics' random chromosomes
  kFrontSkirmishes,             // the statistics' P0 and P_last
  kMeasureSkirmishes,           // CIAO and the master tournament, champions against champions
  kRobustnessSkirmishes,
  kReplaySkirmishes,  // recorded into replays
  kClips,             // videos rendered
  kPathFigures,       // path figures rendered
};
inline constexpr int kWorkCount = 9;
inline constexpr EnumNames<Work, kWorkCount> kWorkNames{{
    {Work::kEvolutionSkirmishes, "evolution_skirmishes"},
    {Work::kCoevolutionSkirmishes, "coevolution_skirmishes"},
    {Work::kRandomChromosomeSkirmishes, "random_chromosome_skirmishes"},
    {Work::kFrontSkirmishes, "front_skirmishes"},
    {Work::kMeasureSkirmishes, "measure_skirmishes"},
    {Work::kRobustnessSkirmishes, "robustness_skirmishes"},
    {Work::kReplaySkirmishes, "replay_skirmishes"},
    {Work::kClips, "clips"},
    {Work::kPathFigures, "path_figures"},
}};

// What a stage's work did.
struct StageWork {
  std::array<std::int64_t, kWorkCount> counts{};
  // Wall seconds inside the skirmishes' evaluation (Problem::evaluate,
  // TwoPlayerGame::play); the rest of an evolution stage is NSGA-II's
  // sorting and selection, its files and the set-up.
  double evaluation_seconds = 0;

  std::int64_t& operator[](Work w) { return counts[static_cast<int>(w)]; }
  std::int64_t operator[](Work w) const { return counts[static_cast<int>(w)]; }
  StageWork& operator+=(const StageWork& other);
};

struct Stage {
  StageKind kind;
  std::string name;  // in progress lines: "fronts", "run vultures-seed-01"
  std::vector<std::filesystem::path> inputs;
  std::vector<std::filesystem::path> outputs;
  std::function<void(StageWork&)> work;  // adds what it did
};

// The rule above. A missing input makes a stage not done (its work then
// reads or writes that file: every reader names a missing one).
bool is_done(const Stage& stage);

// Runs `stage` unless it is done. True if it ran.
bool run_stage(const Stage& stage);

}  // namespace micro3d
