#pragma once
// The files of a co-evolution run directory (docs/COEVOLUTION.md, "The run
// directory") other than each side's evolve-style files (run_files.hpp):
// champions, the hall of fame, the opponents of each generation, its games,
// the game counts and the checkpoint.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "nsga2/coevolution.hpp"
#include "rundir/run_files.hpp"

namespace micro3d {

// One opponent of one side in one generation.
struct OpponentRow {
  int generation = 0;
  int side = 0;          // the side tested
  std::uint64_t id = 0;  // the opponent, of the other side
  OpponentSource source = OpponentSource::kPopulation;
};
std::vector<OpponentRow> opponent_rows(const GenerationGames& games);

struct GameCount {
  int generation = 0;
  int games = 0;           // (side 0 id, side 1 id, scenario) pairings
  int distinct_games = 0;  // distinct (genome, genome, scenario): skirmishes needed
};

struct CoevolutionCheckpoint {
  Coevolution::Snapshot snapshot;
  std::array<std::vector<GenerationRecord>, kGameSides> history;  // per side
  std::vector<OpponentRow> opponents;
  std::vector<GameCount> counts;
};

// generation,side,id,NAMES...,genome: one row per generation and side.
std::string champions_csv(const std::array<std::vector<Champion>, kGameSides>& champions,
                          const std::vector<std::string>& names);
// The same columns, one row per member of the hall of fame (generation: the
// one it entered), by generation then side.
std::string hall_of_fame_csv(const std::array<std::vector<Champion>, kGameSides>& hall,
                             const std::vector<std::string>& names);
// generation,side,opponent_id,source
std::string opponents_csv(const std::vector<OpponentRow>& rows);
// generation,games,distinct_games
std::string game_counts_csv(const std::vector<GameCount>& counts);
// scenario,id0,id1,NAME_0...,NAME_1...: games/gen-NNN.csv, one row per pairing.
std::string games_csv(const GenerationGames& games, const std::vector<std::string>& names);
// "games/gen-007.csv"
std::string games_file_name(int generation);

std::string coevolution_checkpoint_json(const CoevolutionCheckpoint& checkpoint);
// Throws InputError naming `path` for anything malformed.
CoevolutionCheckpoint read_coevolution_checkpoint(const std::string& path,
                                                  const std::array<int, kGameSides>& genome_bits,
                                                  int objective_count);

}  // namespace micro3d
