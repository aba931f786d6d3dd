#pragma once
// A skirmish observer that streams the skirmish into a replay file: the one
// place where the simulator and the replay format meet.
#include <memory>
#include <string>
#include <vector>

#include "replays/replay_writer.hpp"
#include "sim/skirmish.hpp"

namespace micro3d {

class ReplayRecorder : public SkirmishObserver {
 public:
  // `meta` needs the scenario, seed, sides, member and inputs; the unit
  // facts are filled in from the skirmish. The file appears at `path` when
  // the skirmish ends (on_end), complete, or not at all.
  ReplayRecorder(std::string path, replay::Metadata meta);

  void on_start(const SkirmishModel& model, const SkirmishState& state) override;
  void on_tick(const SkirmishModel& model, const SkirmishState& state) override;
  void on_end(const SkirmishModel& model, const SkirmishState& state,
              const Outcome& outcome) override;

  std::uint64_t bytes_written() const { return bytes_; }
  int frames() const { return frames_; }

 private:
  std::string path_;
  replay::Metadata meta_;
  std::unique_ptr<replay::ReplayWriter> writer_;
  replay::Frame frame_;
  std::vector<replay::Shot> shots_;
  std::vector<replay::Death> deaths_;
  std::uint64_t bytes_ = 0;
  int frames_ = 0;
};

}  // namespace micro3d
