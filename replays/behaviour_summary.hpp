#pragma once
// Each side's behaviour over a set of replays: how often each label came
// first, and the medians of the metrics the paper's words on behaviour ask
// about (docs/BEHAVIOUR.md, "Summaries"): "kiting", "tight circling on a
// plane", "change altitude more frequently", "sticking close together".
#include <array>
#include <map>
#include <string>
#include <vector>

#include "replays/behaviour.hpp"

namespace micro3d::replay {

struct SideSummary {
  std::string name;                   // the side's name in the first replay's metadata
  std::string composition;            // and its units there, e.g. "3 FVulture"
  int replays = 0;                    // replays summarised
  std::map<std::string, int> labels;  // label -> replays whose side had it first
  double turn_rate = 0;               // medians over the replays of SideBehaviour's fields
  double tight_turn_share = 0;
  double climb_reversals = 0;
  double spread = 0;
  double altitude_spread = 0;
};

// The summarised metrics: each SideBehaviour field and the SideSummary
// field that holds its median, by the name `replay summary --json` gives it.
struct SummaryMetric {
  const char* name;
  double SideBehaviour::*of;
  double SideSummary::*median;
};
inline constexpr SummaryMetric kSummaryMetrics[] = {
    {"turn_rate", &SideBehaviour::turn_rate, &SideSummary::turn_rate},
    {"tight_turn_share", &SideBehaviour::tight_turn_share, &SideSummary::tight_turn_share},
    {"climb_reversals_per_minute", &SideBehaviour::climb_reversals, &SideSummary::climb_reversals},
    {"spread", &SideBehaviour::spread, &SideSummary::spread},
    {"altitude_spread", &SideBehaviour::altitude_spread, &SideSummary::altitude_spread}};

// One entry per side (player, opponent); a side with no replays keeps zeros.
// Medians of an even count are the mean of the two middle values.
// Names and compositions are left empty.
std::array<SideSummary, kSides> summarise_behaviour(const std::vector<Behaviour>& behaviours);

// The same for replay files, read and analysed one at a time (the sides'
// names and compositions from the first). Throws ReplayError for a damaged file.
std::array<SideSummary, kSides> summarise_replay_files(const std::vector<std::string>& files);

// "kiting 5, standoff 3": labels by count (most first, then by name).
std::string label_counts(const SideSummary& s);

}  // namespace micro3d::replay
