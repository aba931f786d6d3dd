#pragma once
// Stage 3 of `micro3d experiment coevolution`: the robustness table,
// DIR/robustness.csv. Each co-evolved side's final champion (the knee of its
// last front, docs/COEVOLUTION.md "Champion") and each one-sided run's front
// member with the most damage done play against the baseline, against the
// one-sided runs' members and against the co-evolved champions of the other
// side, scored with evolution's own problem (evaluation_problem_spec, the
// other side a fixed controller) from the evaluated side's view: means of
// damage done and survival over the co-evolution's training scenarios (its
// placements and tick limit), and over random placements of the 'random'
// scenario where one exists for the composition (FVultures against
// FZealots; the mixed sides have the training scenarios only).
#include <string>
#include <vector>

#include "base/enum_names.hpp"
#include "experiment/coevolution_context.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

// What a controller of the table is, by how it was made.
enum class ControllerOrigin { kBaseline, kOneSided, kCoevolved };
inline constexpr EnumNames<ControllerOrigin, 3> kControllerOriginNames{
    {{ControllerOrigin::kBaseline, "baseline"},
     {ControllerOrigin::kOneSided, "one-sided"},
     {ControllerOrigin::kCoevolved, "co-evolved"}}};

struct RobustnessRow {
  std::string group;      // vultures-zealots or mixed
  std::string evaluated;  // "co-evolved FVultures, seed 1 (champion id 412 of gen 74)"
  ControllerOrigin evaluated_kind = ControllerOrigin::kCoevolved;  // co-evolved or one-sided
  int side = 0;                                                    // the side it plays
  std::string opponent;                                            // the fixed controller, named
  ControllerOrigin opponent_kind = ControllerOrigin::kBaseline;
  bool trained_against = false;  // the opponent it evolved against (or with)
  std::string scenarios;         // training or random:N
  int skirmishes = 0;
  double damage_done = 0, survival = 0;
};

// The one writer and reader of robustness.csv:
// group,evaluated,evaluated_kind,side,opponent,opponent_kind,trained_against,scenarios,
// skirmishes,damage_done,survival (texts quoted, numbers exact decimals).
std::string robustness_csv(const std::vector<RobustnessRow>& rows);
std::vector<RobustnessRow> read_robustness_csv(const std::string& path);

Stage robustness_stage(const CoevolutionContext& c);

}  // namespace micro3d
