#pragma once
// What competitive co-evolution (nsga2/coevolution.hpp) plays: a game of two
// sides, each steered by a bit string of its own length, on a few fixed
// scenarios, whose outcome scores both sides at once. Like a problem
// (nsga2/problem.hpp) for NSGA-II, a game knows nothing of the algorithm;
// unlike one, it scores pairs of genomes, not genomes.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "nsga2/problem.hpp"

namespace micro3d {

inline constexpr int kGameSides = 2;

// One game: side 0's genome against side 1's on one scenario. The genomes
// are owned by the caller and outlive the call to play().
struct GamePairing {
  std::array<const Genome*, kGameSides> genomes{};
  int scenario = 0;
};

// A game's outcome: each side's objectives, from that side's view, all
// maximised.
struct GameResult {
  std::array<std::vector<double>, kGameSides> objectives;
};

class TwoPlayerGame {
 public:
  virtual ~TwoPlayerGame() = default;

  virtual int genome_bits(int side) const = 0;
  virtual int scenario_count() const = 0;
  // The same objectives for both sides.
  virtual int objective_count() const = 0;
  virtual std::vector<std::string> objective_names() const = 0;
  // The point each side's hypervolume is measured from.
  virtual std::vector<double> reference_point() const = 0;

  // Writes the outcome of pairings[i] into out[i]. An outcome must depend
  // only on the pairing and on `generation`'s epoch (never on the order, the
  // batch or the thread a game is played on).
  virtual void play(std::span<const GamePairing> pairings, int generation,
                    std::span<GameResult> out) = 0;

  // Games with equal genomes, scenario and epoch have equal outcomes, so a
  // game is played once per epoch; games whose outcome changes with the
  // generation (placements drawn afresh) return the generation.
  virtual std::uint64_t epoch(int /*generation*/) const { return 0; }
};

// Who won a game, or a series of games summarised by its mean objectives:
// the side whose objectives add up to more (docs/COEVOLUTION.md, "Beats").
// For the micro game, with damage done and survival, the sum for side 0 is
// dd0 + (1 - dd1) and for side 1 dd1 + (1 - dd0): the side that destroyed
// the larger share of the other's hit points wins.
// `margin` is side 0's sum minus side 1's; winner 0, 1, or -1 for a draw.
double game_margin(const GameResult& result);
int game_winner(const GameResult& result);

// A game's identity for deduplication: both genomes' bytes and the scenario.
std::string game_key(const Genome& genome0, const Genome& genome1, int scenario);

}  // namespace micro3d
