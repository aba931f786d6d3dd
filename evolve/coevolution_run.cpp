#include "evolve/coevolution_run.hpp"

#include <chrono>
#include <filesystem>
#include <memory>

#include "evolve/coevolution_files.hpp"
#include "evolve/interrupt.hpp"
#include "evolve/progress.hpp"
#include "evolve/run_files.hpp"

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
  const auto started = std::chrono::steady_clock::now();
  double seconds_before = 0;
  auto elapsed = [&] {
    return seconds_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  auto side_dir = [&](int s) { return dir / settings.side_names[s]; };
  std::vector<GenerationRecord> latest(kGameSides);
  auto record = [&] {
    // Data files first, the checkpoint last: a run killed in between redoes
    // this generation and rewrites the same bytes.
    const double seconds = elapsed();
    const int generation = co->generation();
    for (int s = 0; s < kGameSides; ++s) {
      const Nsga2& ga = co->side(s);
      latest[s] = summarise(ga, reference, seconds);
      state.history[s].push_back(latest[s]);
      write_file_atomically((side_dir(s) / generation_file_name(generation)).string(),
                            population_csv(ga.population(), names));
      write_file_atomically((side_dir(s) / "front.csv").string(),
                            population_csv(ga.first_front(), names));
      write_file_atomically((side_dir(s) / "generations.csv").string(),
                            generations_csv(state.history[s], names));
    }
    const GenerationGames& games = co->last_games();
    const std::vector<OpponentRow> opponents = opponent_rows(games);
    state.opponents.insert(state.opponents.end(), opponents.begin(), opponents.end());
    state.counts.push_back(
        {generation, static_cast<int>(games.games.size()), games.distinct_games});
    write_file_atomically((dir / games_file_name(generation)).string(), games_csv(games, names));
    write_file_atomically((dir / "opponents.csv").string(), opponents_csv(state.opponents));
    write_file_atomically((dir / "generations.csv").string(), game_counts_csv(state.counts));
    const std::array<std::vector<Champion>, kGameSides> champions = {co->champions(0),
                                                                     co->champions(1)};
    const std::array<std::vector<Champion>, kGameSides> hall = {co->hall_of_fame(0),
                                                                co->hall_of_fame(1)};
    write_file_atomically((dir / "champions.csv").string(), champions_csv(champions, names));
    write_file_atomically((dir / "hall_of_fame.csv").string(), hall_of_fame_csv(hall, names));
    state.snapshot = co->snapshot();
    write_file_atomically(checkpoint_path, coevolution_checkpoint_json(state));
  };

  int done_generations = 0;
  if (settings.resume && fs::exists(checkpoint_path)) {
    state = read_coevolution_checkpoint(checkpoint_path, genome_bits(game), game.objective_count());
    seconds_before = state.history[0].back().seconds;
    co = std::make_unique<Coevolution>(game, settings.coevolution, state.snapshot);
    done_generations = co->generation() + 1;
  } else {
    for (int s = 0; s < kGameSides; ++s) fs::create_directories(side_dir(s) / "population");
    fs::create_directories(dir / "games");
    write_file_atomically((dir / "run.yaml").string(), settings.run_yaml);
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
  if (guard.stop_requested()) result = RunResult::kInterrupted;
  if (settings.progress) progress.finish();
  return result;
}

}  // namespace micro3d
