#include "rundir/coevolution_run.hpp"

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "base/atomic_file.hpp"
#include "rundir/background_writer.hpp"
#include "rundir/coevolution_files.hpp"
#include "rundir/interrupt.hpp"
#include "rundir/progress.hpp"
#include "rundir/run_files.hpp"
#include "rundir/run_lifecycle.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

std::array<int, kGameSides> genome_bits(const TwoPlayerGame& game) {
  return {game.genome_bits(0), game.genome_bits(1)};
}

}  // namespace

StoredCoevolution read_stored_coevolution(const std::string& dir, const TwoPlayerGame& game) {
  const CoevolutionCheckpoint c = read_coevolution_checkpoint(
      (fs::path(dir) / "checkpoint.json").string(), genome_bits(game), game.objective_count());
  return {c.snapshot.generation, c.snapshot.champions};
}

RunResult run_coevolution(TwoPlayerGame& game, const CoevolutionRunSettings& settings) {
  const fs::path dir(settings.dir);
  const std::string checkpoint_path = (dir / "checkpoint.json").string();
  const std::vector<std::string> names = game.objective_names();
  const std::vector<double> reference = game.reference_point();
  InterruptGuard guard;

  CoevolutionCheckpoint state;
  std::unique_ptr<Coevolution> co;
  RunClock clock;
  auto side_dir = [&](int s) { return dir / settings.side_names[s]; };
  std::vector<GenerationRecord> latest(kGameSides);
  // A generation's files are formatted here and written in order, the
  // checkpoint last, on the writer's thread while the next generation plays
  // (rundir/background_writer.hpp). A run killed in between redoes this
  // generation and rewrites the same bytes.
  BackgroundWriter writer;
  auto record = [&] {
    const double seconds = clock.elapsed();
    const int generation = co->generation();
    std::vector<std::pair<std::string, std::string>> files;
    auto add = [&files](const fs::path& path, std::string content) {
      files.emplace_back(path.string(), std::move(content));
    };
    for (int s = 0; s < kGameSides; ++s) {
      const Nsga2& ga = co->side(s);
      latest[s] = summarise(ga, reference, seconds);
      state.history[s].push_back(latest[s]);
      add(side_dir(s) / generation_file_name(generation), population_csv(ga.population(), names));
      add(side_dir(s) / "front.csv", population_csv(ga.first_front(), names));
      add(side_dir(s) / "generations.csv", generations_csv(state.history[s], names));
    }
    const GenerationGames& games = co->last_games();
    const std::vector<OpponentRow> opponents = opponent_rows(games);
    state.opponents.insert(state.opponents.end(), opponents.begin(), opponents.end());
    state.counts.push_back(
        {generation, static_cast<int>(games.games.size()), games.distinct_games});
    add(dir / games_file_name(generation), games_csv(games, names));
    add(dir / "opponents.csv", opponents_csv(state.opponents));
    add(dir / "generations.csv", game_counts_csv(state.counts));
    const std::array<std::vector<Champion>, kGameSides> champions = {co->champions(0),
                                                                     co->champions(1)};
    const std::array<std::vector<Champion>, kGameSides> hall = {co->hall_of_fame(0),
                                                                co->hall_of_fame(1)};
    add(dir / "champions.csv", champions_csv(champions, names));
    add(dir / "hall_of_fame.csv", hall_of_fame_csv(hall, names));
    state.snapshot = co->snapshot();
    add(checkpoint_path, coevolution_checkpoint_json(state));
    writer.submit([files = std::move(files)] {
      for (const auto& [path, content] : files) write_file_atomically(path, content);
    });
  };

  int done_generations = 0;
  const std::vector<std::string> folders = {settings.side_names[0] + "/population",
                                            settings.side_names[1] + "/population", "games"};
  if (open_run_directory(settings.dir, settings.resume, folders, settings.run_yaml) ==
      RunStart::kResumed) {
    state = read_coevolution_checkpoint(checkpoint_path, genome_bits(game), game.objective_count());
    clock.resume_at(state.history[0].back().seconds);
    co = std::make_unique<Coevolution>(game, settings.coevolution, state.snapshot);
    done_generations = co->generation() + 1;
  } else {
    co = std::make_unique<Coevolution>(game, settings.coevolution, settings.seed);
  }
  CoevolutionProgress progress(settings.generations, names,
                               {settings.side_names[0], settings.side_names[1]}, done_generations);
  auto report = [&] {
    if (settings.progress)
      progress.update(co->generation(), latest, co->games_simulated(), latest[0].seconds);
  };
  RunResult result = RunResult::kFinished;
  try {
    if (co->generation() < 0) {
      co->initialize();
      record();
      report();
    }
    while (co->generation() + 1 < settings.generations) {
      if (guard.stop_requested()) break;
      co->advance();
      record();
      report();
    }
  } catch (const EvaluationInterrupted&) {
    // Games given up part-way: the generation's files were never written,
    // and the last checkpoint is where --resume continues.
    result = RunResult::kInterrupted;
  }
  writer.wait();  // the last generation's files, whatever stopped the run
  if (guard.stop_requested()) result = RunResult::kInterrupted;
  if (settings.progress) progress.finish();
  return result;
}

}  // namespace micro3d
