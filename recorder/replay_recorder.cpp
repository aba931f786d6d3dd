#include "recorder/replay_recorder.hpp"

#include "recorder/state_frame.hpp"

namespace micro3d {

ReplayRecorder::ReplayRecorder(std::string path, replay::Metadata meta)
    : path_(std::move(path)), meta_(std::move(meta)) {}

void ReplayRecorder::on_start(const SkirmishModel& model, const SkirmishState& state) {
  describe_units(model, state, meta_);
  writer_ = std::make_unique<replay::ReplayWriter>(path_, meta_);
  frame_.resize(state.unit_count);
  fill_frame(model, state, frame_);
  writer_->add_frame(frame_, {}, {});
}

void ReplayRecorder::on_tick(const SkirmishModel& model, const SkirmishState& state) {
  fill_frame(model, state, frame_);
  fill_events(state, shots_, deaths_);
  writer_->add_frame(frame_, shots_, deaths_);
}

void ReplayRecorder::on_end(const SkirmishModel&, const SkirmishState&, const Outcome& outcome) {
  writer_->finish(summary_of(outcome));
  bytes_ = writer_->bytes_written();
  frames_ = writer_->frames();
  writer_.reset();
}

}  // namespace micro3d
