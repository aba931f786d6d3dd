#pragma once
// Competitive multi-objective co-evolution (docs/COEVOLUTION.md): two
// NSGA-II populations (nsga2/nsga2.hpp), one per side of a two-player game
// (nsga2/two_player_game.hpp), each maximising its own objectives. In every
// generation each side is tested against one set of opponents from the
// other side, the same for all its members so that NSGA-II compares them
// on equal terms: a sample of the other population (Rosin and Belew's
// shared sampling, or uniform) and members of the other side's hall of fame
// (its champions of earlier generations). Every member (the parents again,
// since their scores are relative to opponents that have moved on, and the
// offspring) plays every scenario against every opponent; its objectives are
// the means over those games. A game is played once for both sides: the
// games of a generation are deduplicated by (side 0's genome, side 1's
// genome, scenario), and with `reuse_games` a game played in an earlier
// generation (of the same epoch: the same placements) is not played again.
// Generation 0 samples uniformly.
//
// Generation g >= 1, in this order: choose side 0's opponents then side 1's
// (one generator, derive_seed(seed, 3)), breed each side's offspring (each
// engine its own generator, derive_seed(seed, 1 + side)), play, score,
// survive, then name each side's champion (the knee of its first front,
// nsga2/knee.hpp) and add it to its hall of fame. The seed decides
// everything; the thread count of the game never does.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "base/enum_names.hpp"
#include "base/rng.hpp"
#include "nsga2/nsga2.hpp"
#include "nsga2/opponent_selection.hpp"
#include "nsga2/two_player_game.hpp"

namespace micro3d {

struct CoevolutionSettings {
  std::array<Nsga2Settings, kGameSides> ga;  // per side (the cache flag is not used)
  int sample = 3;                            // opponents from the other population
  Sampling sampling = Sampling::kShared;
  int hall_of_fame = 3;  // opponents from the other side's hall of fame
  HallOfFameChoice hall_of_fame_choice = HallOfFameChoice::kUniform;
  // Remember earlier generations' outcomes (games are deterministic);
  // changes how many games are simulated, never a result. Past
  // `remembered_games` outcomes the memory starts afresh from the current
  // generation's (about half a kilobyte each: two genomes' bits and a
  // scenario), bounding it in long runs.
  bool reuse_games = true;
  std::size_t remembered_games = 400000;
};

// A side's champion of a generation; the hall of fame holds each
// individual once, at the generation it first became champion.
struct Champion {
  int generation = 0;
  Individual member;  // objectives as scored in that generation
};

enum class OpponentSource { kPopulation, kHallOfFame };
inline constexpr EnumNames<OpponentSource, 2> kOpponentSourceNames{
    {{OpponentSource::kPopulation, "population"}, {OpponentSource::kHallOfFame, "hall-of-fame"}}};

struct Opponent {
  Individual member;  // of the other side
  OpponentSource source = OpponentSource::kPopulation;
};

// One (side 0 individual, side 1 individual, scenario) game of a generation.
struct PlayedGame {
  int scenario = 0;
  std::array<std::uint64_t, kGameSides> ids{};
  GameResult result;
};

// What a generation played.
struct GenerationGames {
  int generation = 0;
  std::array<std::vector<Opponent>, kGameSides> opponents;  // each side was tested against
  std::vector<PlayedGame> games;                            // each id pairing once
  int distinct_games = 0;  // distinct (genome, genome, scenario) among them
  int simulated = 0;       // of those, played now (not remembered)
};

// Ids of the other side's individuals a member beat in its last generation
// (its mean objectives over the scenarios against theirs, game_winner).
struct BeatRecord {
  std::uint64_t id = 0;
  std::vector<std::uint64_t> beaten;
};

class Coevolution {
 public:
  // Everything needed to continue exactly where the run stood.
  struct Snapshot {
    int generation = -1;
    Rng::State rng{};  // opponent selection
    std::array<Nsga2::Snapshot, kGameSides> sides;
    std::array<std::vector<Champion>, kGameSides> champions;     // one per generation
    std::array<std::vector<Champion>, kGameSides> hall_of_fame;  // distinct, oldest first
    std::array<std::vector<BeatRecord>, kGameSides> beats;       // per population member
  };

  // Throws std::invalid_argument for settings that cannot run (no opponent,
  // a population below 2).
  Coevolution(TwoPlayerGame& game, const CoevolutionSettings& settings, std::uint64_t seed);
  Coevolution(TwoPlayerGame& game, const CoevolutionSettings& settings, const Snapshot& snapshot);
  ~Coevolution();

  void initialize();  // generation 0
  void advance();     // the next generation

  int generation() const { return generation_; }
  const Nsga2& side(int s) const { return *engines_[s]; }
  const std::vector<Champion>& champions(int s) const { return champions_[s]; }
  const std::vector<Champion>& hall_of_fame(int s) const { return hall_of_fame_[s]; }
  const GenerationGames& last_games() const { return last_games_; }
  std::uint64_t games_simulated() const { return simulated_; }  // by this object
  Snapshot snapshot() const;

  // The opponents side `s` would be tested against by the selection rule
  // alone (exposed for tests): from the other side's `population` with its
  // beat records, and its hall of fame.
  static std::vector<Opponent> choose_opponents(const CoevolutionSettings& settings,
                                                const std::vector<Individual>& population,
                                                const std::vector<BeatRecord>& beats,
                                                const std::vector<Champion>& hall_of_fame,
                                                bool first_generation, Rng& rng);

 private:
  class SideProblem;
  void check_settings() const;
  void play_generation(std::array<std::vector<Individual>, kGameSides>& members);
  void finish_generation();

  TwoPlayerGame& game_;
  CoevolutionSettings settings_;
  Rng rng_;
  int generation_ = -1;
  std::array<std::unique_ptr<SideProblem>, kGameSides> problems_;
  std::array<std::unique_ptr<Nsga2>, kGameSides> engines_;
  std::array<std::vector<Champion>, kGameSides> champions_, hall_of_fame_;
  std::array<std::vector<BeatRecord>, kGameSides> beats_;
  GenerationGames last_games_;
  // Earlier generations' outcomes by game key, and their epoch.
  std::unordered_map<std::string, GameResult> remembered_;
  std::uint64_t remembered_epoch_ = 0;
  std::uint64_t simulated_ = 0;
};

}  // namespace micro3d
