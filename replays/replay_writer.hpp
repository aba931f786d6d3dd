#pragma once
// Streams a replay to disk while a skirmish runs: frames are coded into a
// chunk buffer and each full chunk is written out, so memory does not grow
// with the length of the skirmish. The file is base's AtomicFile: renamed
// into place by finish(), removed if the writer is destroyed unfinished, so
// a replay appears complete or not at all.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "base/atomic_file.hpp"
#include "replays/byte_io.hpp"
#include "replays/frame_codec.hpp"
#include "replays/quantisation.hpp"
#include "replays/replay.hpp"
#include "replays/replay_format.hpp"

namespace micro3d::replay {

class ReplayWriter {
 public:
  static constexpr int kDefaultChunkFrames = 128;

  // Throws IoError if the temporary file cannot be created or written.
  ReplayWriter(std::string path, Metadata meta, int chunk_frames = kDefaultChunkFrames);
  ~ReplayWriter();
  ReplayWriter(const ReplayWriter&) = delete;
  ReplayWriter& operator=(const ReplayWriter&) = delete;

  // Frames come in tick order from tick 0 (the start); `shots` and `deaths`
  // are the events of that tick.
  void add_frame(const Frame& frame, std::span<const Shot> shots, std::span<const Death> deaths);
  // Writes the summary, the index and the footer, then renames into place.
  void finish(const Summary& summary);

  const Metadata& metadata() const { return meta_; }
  int frames() const { return next_tick_; }
  std::uint64_t bytes_written() const { return offset_; }

 private:
  void write_chunk(std::uint32_t tag, const std::vector<std::uint8_t>& payload);
  void write_bytes(const std::vector<std::uint8_t>& bytes);
  void flush_ticks();

  std::unique_ptr<AtomicFile> file_;  // null once finished
  Metadata meta_;
  Quantisation q_;
  FrameCodec codec_;
  int chunk_frames_;
  int next_tick_ = 0;
  int chunk_first_ = 0;
  ByteWriter frames_;  // the records of the chunk being filled
  ByteWriter scratch_;
  std::vector<format::ChunkEntry> index_;
  std::uint64_t offset_ = 0;
};

// Writes a whole in-memory replay (frames[t].tick must be t).
void save_replay(const std::string& path, const Replay& replay,
                 int chunk_frames = ReplayWriter::kDefaultChunkFrames);

}  // namespace micro3d::replay
