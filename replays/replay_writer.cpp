#include "replays/replay_writer.hpp"

#include <stdexcept>
#include <string_view>

namespace micro3d::replay {

ReplayWriter::ReplayWriter(std::string path, Metadata meta, int chunk_frames)
    : meta_(std::move(meta)),
      codec_(static_cast<int>(meta_.units.size()), q_, meta_.dt, format::kVersion),
      chunk_frames_(chunk_frames) {
  if (chunk_frames_ < 1 || chunk_frames_ > format::kMaxChunkFrames)
    throw std::invalid_argument("replay writer: chunk_frames out of range");
  if (meta_.units.empty()) throw std::invalid_argument("replay writer: no units");
  file_ = std::make_unique<AtomicFile>(std::move(path));
  scratch_.raw(format::kMagic);
  scratch_.u32(format::kVersion);
  scratch_.u32(crc32(scratch_.bytes()));
  write_bytes(scratch_.bytes());
  scratch_.clear();
  format::encode_metadata(meta_, q_, chunk_frames_, scratch_);
  write_chunk(format::kMetaTag, scratch_.bytes());
}

ReplayWriter::~ReplayWriter() = default;

void ReplayWriter::write_bytes(const std::vector<std::uint8_t>& bytes) {
  file_->write(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  offset_ += bytes.size();
}

void ReplayWriter::write_chunk(std::uint32_t tag, const std::vector<std::uint8_t>& payload) {
  if (payload.size() > 0xFFFFFFFFu) throw std::invalid_argument("replay writer: chunk over 4 GiB");
  ByteWriter head;
  head.u32(tag);
  head.u32(static_cast<std::uint32_t>(payload.size()));
  std::uint32_t crc = crc32(head.bytes());
  crc = crc32(payload, crc);
  ByteWriter tail;
  tail.u32(crc);
  write_bytes(head.bytes());
  write_bytes(payload);
  write_bytes(tail.bytes());
}

void ReplayWriter::add_frame(const Frame& frame, std::span<const Shot> shots,
                             std::span<const Death> deaths) {
  if (!file_) throw std::logic_error("replay writer: add_frame after finish");
  if (frame.tick != next_tick_) throw std::invalid_argument("replay writer: frames out of order");
  const bool key = next_tick_ == chunk_first_;
  codec_.encode(frame, shots, deaths, key, frames_);
  ++next_tick_;
  if (next_tick_ - chunk_first_ == chunk_frames_) flush_ticks();
}

void ReplayWriter::flush_ticks() {
  const int count = next_tick_ - chunk_first_;
  if (count == 0) return;
  scratch_.clear();
  scratch_.varint(chunk_first_);
  scratch_.varint(count);
  scratch_.raw(frames_.bytes());
  index_.push_back({chunk_first_, count, offset_});
  write_chunk(format::kTicksTag, scratch_.bytes());
  frames_.clear();
  chunk_first_ = next_tick_;
}

void ReplayWriter::finish(const Summary& summary) {
  if (!file_) throw std::logic_error("replay writer: finish twice");
  if (next_tick_ == 0) throw std::invalid_argument("replay writer: no frames");
  if (summary.ticks + 1 != next_tick_)
    throw std::invalid_argument("replay writer: summary ticks disagree with the frames");
  flush_ticks();
  const std::uint64_t summary_offset = offset_;
  scratch_.clear();
  format::encode_summary(summary, scratch_);
  write_chunk(format::kSummaryTag, scratch_.bytes());
  const std::uint64_t index_offset = offset_;
  scratch_.clear();
  scratch_.varint(summary_offset);
  scratch_.varint(index_.size());
  for (const auto& e : index_) {
    scratch_.varint(e.first_tick);
    scratch_.varint(e.frames);
    scratch_.varint(e.offset);
  }
  write_chunk(format::kIndexTag, scratch_.bytes());
  scratch_.clear();
  scratch_.u64(index_offset);
  scratch_.raw(format::kFooterMagic);
  scratch_.u32(crc32(scratch_.bytes()));
  write_bytes(scratch_.bytes());
  file_->commit();
  file_.reset();
}

void save_replay(const std::string& path, const Replay& replay, int chunk_frames) {
  ReplayWriter writer(path, replay.meta, chunk_frames);
  std::size_t shot = 0, death = 0;
  for (const Frame& f : replay.frames) {
    const std::size_t shots_begin = shot, deaths_begin = death;
    while (shot < replay.shots.size() && replay.shots[shot].tick == f.tick) ++shot;
    while (death < replay.deaths.size() && replay.deaths[death].tick == f.tick) ++death;
    writer.add_frame(f, std::span(replay.shots).subspan(shots_begin, shot - shots_begin),
                     std::span(replay.deaths).subspan(deaths_begin, death - deaths_begin));
  }
  if (shot != replay.shots.size() || death != replay.deaths.size())
    throw std::invalid_argument("save_replay: events out of tick order");
  writer.finish(replay.summary);
}

}  // namespace micro3d::replay
