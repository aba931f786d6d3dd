#pragma once
// Reads a replay file: the header, footer, index, metadata and summary when
// opened (every structure checked, nothing allocated beyond what the file's
// size allows), the frames chunk by chunk on demand, so any tick can be
// reached without decoding the ones before its chunk.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "replays/quantisation.hpp"
#include "replays/replay.hpp"
#include "replays/replay_format.hpp"

namespace micro3d::replay {

class ReplayReader {
 public:
  // Throws ReplayError ("FILE: byte offset N: ...") for anything but a
  // well-formed replay of a supported version.
  explicit ReplayReader(std::string path);

  const std::string& path() const { return path_; }
  const Metadata& metadata() const { return meta_; }
  const Summary& summary() const { return summary_; }
  const Quantisation& quantisation() const { return q_; }
  std::uint64_t file_size() const { return size_; }
  std::uint32_t version() const { return version_; }  // the file's format version
  int frame_count() const { return frame_count_; }

  // The state at `tick` (0 .. frame_count() - 1). The reference stays valid
  // until the next call.
  const Frame& frame(int tick);

  // Every frame and event of chunk `index` (events appended).
  int chunk_count() const { return static_cast<int>(chunks_.size()); }
  std::uint64_t chunk_offset(int index) const { return chunks_.at(index).offset; }
  std::uint64_t summary_offset() const { return summary_offset_; }
  void read_chunk(int index, std::vector<Frame>& frames, std::vector<Shot>& shots,
                  std::vector<Death>& deaths);

 private:
  std::vector<std::uint8_t> read_bytes(std::uint64_t offset, std::uint64_t n);
  // The payload of the chunk at `offset` that must end exactly at `end`.
  std::vector<std::uint8_t> read_chunk_payload(std::uint64_t offset, std::uint64_t end,
                                               std::uint32_t tag, const char* name);
  void read_index(std::uint64_t index_offset);

  std::string path_;
  std::uint32_t version_ = 0;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  Metadata meta_;
  Quantisation q_;
  Summary summary_;
  std::uint64_t summary_offset_ = 0;
  std::vector<format::ChunkEntry> chunks_;
  int frame_count_ = 0;

  // The chunk decoded last, for frame().
  int cached_chunk_ = -1;
  std::vector<Frame> cached_frames_;
  std::vector<Shot> scratch_shots_;
  std::vector<Death> scratch_deaths_;
};

// The whole replay in memory, every chunk read and checked; `grid`, when
// given, receives the quantisation the file was written with.
Replay load_replay(const std::string& path, Quantisation* grid = nullptr);

}  // namespace micro3d::replay
