#pragma once
// What a skirmish was, for Python (micro3d.Outcome): its outcome, and when
// it was recorded or read from a replay, every tick's state and its events
// as NumPy arrays. Both come from replay::Frame, the state as the recorder
// converts it (recorder/state_frame): simulate(record=...) takes the frames
// before the replay quantises them, read_replay the frames as the file holds
// them (positions within 1/512 unit), in the same arrays.
#include <memory>
#include <optional>
#include <vector>

#include "python/py_common.hpp"
#include "replays/replay.hpp"
#include "sim/skirmish.hpp"

namespace micro3d::python {

// Every frame's units, tick-major: positions[(t * units + i) * 3 + axis].
struct Trajectory {
  int units = 0;
  int frames = 0;
  std::vector<double> positions, velocities, headings;  // [frames, units, 3]
  std::vector<double> hp, cooldown;                     // [frames, units]; cooldown: fraction
  std::vector<std::uint8_t> alive;                      // [frames, units]
  std::vector<int> im_cell;                             // [frames, 2]
  std::vector<double> im_target;                        // [frames, 2, 3]
  std::vector<replay::Shot> shots;
  std::vector<replay::Death> deaths;

  void add_frame(const replay::Frame& frame);
};

// Records a skirmish as a Trajectory and its metadata (the recorder's
// metadata_of and describe_units), passing every call on to `next` (the
// ReplayRecorder when a file is written too; may be null).
class TrajectoryObserver : public SkirmishObserver {
 public:
  TrajectoryObserver(replay::Metadata meta, SkirmishObserver* next);
  void on_start(const SkirmishModel& model, const SkirmishState& state) override;
  void on_tick(const SkirmishModel& model, const SkirmishState& state) override;
  void on_end(const SkirmishModel& model, const SkirmishState& state,
              const Outcome& outcome) override;

  Trajectory trajectory;
  replay::Metadata meta;

 private:
  SkirmishObserver* next_;
  replay::Frame frame_;
  std::vector<replay::Shot> shots_;
  std::vector<replay::Death> deaths_;
};

// micro3d.Outcome. Built with the GIL held.
py::object make_outcome(const Outcome& outcome, double dt, Trajectory* trajectory,
                        const replay::Metadata* meta);

// A replay's metadata as a dict (program, scenario, seed, dt, tick_limit,
// world bounds, types, sides, member, inputs).
py::dict metadata_dict(const replay::Metadata& meta);

}  // namespace micro3d::python
