#pragma once
// The simulator's per-tick state in the replay's terms: the one conversion
// between sim/ and replays/, used by the recorder and by verification alike.
#include <vector>

#include "replays/replay.hpp"
#include "sim/skirmish.hpp"

namespace micro3d {

// Static facts a viewer needs: unit types and the units' types and sides.
void describe_units(const SkirmishModel& model, const SkirmishState& state, replay::Metadata& meta);

// `frame` (already sized for the state's units) from `state`.
void fill_frame(const SkirmishModel& model, const SkirmishState& state, replay::Frame& frame);
// The events of the tick just taken (replacing the vectors' contents).
void fill_events(const SkirmishState& state, std::vector<replay::Shot>& shots,
                 std::vector<replay::Death>& deaths);
replay::Summary summary_of(const Outcome& outcome);
// Its inverse: the outcome a replay's summary records, with each side's unit
// count from the metadata (a replay's objectives are those of its outcome:
// objectives_of(outcome_of(...), side)).
Outcome outcome_of(const replay::Metadata& meta, const replay::Summary& summary);

}  // namespace micro3d
