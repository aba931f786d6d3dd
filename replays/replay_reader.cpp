#include "replays/replay_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "replays/byte_io.hpp"
#include "replays/frame_codec.hpp"
#include "replays/replay_error.hpp"

namespace micro3d::replay {

using format::ChunkEntry;

// A fuzzer cannot forge CRC-32s; built for fuzzing, the reader skips the
// chunk checksums so that the decoders behind them are exercised too.
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr bool kCheckChecksums = false;
#else
constexpr bool kCheckChecksums = true;
#endif

ReplayReader::ReplayReader(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec)) throw ReplayError(path_, "is a directory");
  in_.open(path_, std::ios::binary);
  if (!in_) throw ReplayError(path_, std::string("cannot open: ") + std::strerror(errno));
  in_.seekg(0, std::ios::end);
  size_ = static_cast<std::uint64_t>(in_.tellg());

  constexpr std::uint64_t kMinSize = format::kHeaderBytes + format::kFooterBytes;
  {
    const auto head = read_bytes(0, std::min<std::uint64_t>(size_, format::kHeaderBytes));
    if (head.size() < format::kMagic.size() ||
        !std::equal(format::kMagic.begin(), format::kMagic.end(), head.begin()))
      throw ReplayError(path_, 0, "not a micro3d replay (no .m3r signature)");
    if (size_ < kMinSize)
      throw ReplayError(path_, size_, "truncated: " + std::to_string(size_) + " bytes");
    ByteReader r(head, 0, path_);
    r.u64();
    version_ = r.u32();
    if (crc32(std::span(head).first(12)) != r.u32())
      throw ReplayError(path_, 12, "header checksum mismatch");
    if (version_ < format::kOldestVersion || version_ > format::kVersion)
      throw ReplayError(path_, 8,
                        "unsupported replay version " + std::to_string(version_) +
                            " (this program reads versions " +
                            std::to_string(format::kOldestVersion) + " to " +
                            std::to_string(format::kVersion) + ")");
  }
  const std::uint64_t footer_at = size_ - format::kFooterBytes;
  std::uint64_t index_offset = 0;
  {
    const auto foot = read_bytes(footer_at, format::kFooterBytes);
    ByteReader r(foot, footer_at, path_);
    index_offset = r.u64();
    if (!std::equal(format::kFooterMagic.begin(), format::kFooterMagic.end(), foot.begin() + 8) ||
        crc32(std::span(foot).first(12)) != ByteReader(std::span(foot).subspan(12), 0, path_).u32())
      throw ReplayError(path_, footer_at,
                        "no valid footer: the file is truncated or was not finished");
    if (index_offset < kMinSize || index_offset >= footer_at)
      throw ReplayError(path_, footer_at, "index offset out of range");
  }
  read_index(index_offset);

  {
    const auto payload = read_chunk_payload(format::kHeaderBytes, chunks_.front().offset,
                                            format::kMetaTag, "metadata");
    ByteReader r(payload, format::kHeaderBytes + 8, path_);
    int chunk_frames = 0;
    format::decode_metadata(r, version_, meta_, q_, chunk_frames);
    for (std::size_t c = 0; c < chunks_.size(); ++c)
      if (chunks_[c].frames > chunk_frames)
        throw ReplayError(
            path_, index_offset + 8,
            "index entry " + std::to_string(c) + " holds more frames than a chunk may");
  }
  {
    const auto payload =
        read_chunk_payload(summary_offset_, index_offset, format::kSummaryTag, "summary");
    ByteReader r(payload, summary_offset_ + 8, path_);
    format::decode_summary(r, summary_);
    if (summary_.ticks + 1 != frame_count_)
      throw ReplayError(path_, summary_offset_ + 8,
                        "summary says " + std::to_string(summary_.ticks) +
                            " ticks but the file holds " + std::to_string(frame_count_) +
                            " frames");
  }
}

std::vector<std::uint8_t> ReplayReader::read_bytes(std::uint64_t offset, std::uint64_t n) {
  std::vector<std::uint8_t> bytes(n);
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(offset));
  in_.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(n));
  if (static_cast<std::uint64_t>(in_.gcount()) != n)
    throw ReplayError(path_, offset, "cannot read " + std::to_string(n) + " bytes");
  return bytes;
}

std::vector<std::uint8_t> ReplayReader::read_chunk_payload(std::uint64_t offset, std::uint64_t end,
                                                           std::uint32_t tag, const char* name) {
  if (end < offset + format::kChunkOverhead)
    throw ReplayError(path_, offset, std::string("no room for the ") + name + " chunk");
  const auto head = read_bytes(offset, 8);
  ByteReader r(head, offset, path_);
  const std::uint32_t found = r.u32();
  const std::uint32_t length = r.u32();
  if (found != tag)
    throw ReplayError(path_, offset, std::string("expected the ") + name + " chunk");
  if (length != end - offset - format::kChunkOverhead)
    throw ReplayError(path_, offset + 4, std::string("bad length of the ") + name + " chunk");
  auto payload = read_bytes(offset + 8, length);
  const auto tail = read_bytes(offset + 8 + length, 4);
  std::uint32_t crc = crc32(head);
  crc = crc32(payload, crc);
  if (crc != ByteReader(tail, 0, path_).u32() && kCheckChecksums)
    throw ReplayError(path_, offset,
                      std::string("checksum mismatch in the ") + name + " chunk (" +
                          std::to_string(length + format::kChunkOverhead) + " bytes from here)");
  return payload;
}

void ReplayReader::read_index(std::uint64_t index_offset) {
  const auto payload =
      read_chunk_payload(index_offset, size_ - format::kFooterBytes, format::kIndexTag, "index");
  ByteReader r(payload, index_offset + 8, path_);
  const std::uint64_t at = r.offset();
  summary_offset_ = r.varint();
  if (summary_offset_ < format::kHeaderBytes || summary_offset_ >= index_offset)
    r.fail_at(at, "summary offset out of range");
  // A chunk entry takes at least three bytes.
  const auto count = r.count(1, static_cast<std::int64_t>(r.remaining() / 3), "chunk count");
  chunks_.resize(count);
  std::uint64_t previous = format::kHeaderBytes;
  int next_tick = 0;
  for (ChunkEntry& e : chunks_) {
    const std::uint64_t entry_at = r.offset();
    e.first_tick = static_cast<int>(r.count(0, format::kMaxTicks, "first tick"));
    e.frames = static_cast<int>(r.count(1, format::kMaxTicks, "frame count"));
    e.offset = r.varint();
    if (e.first_tick != next_tick) r.fail_at(entry_at, "chunks do not follow each other in time");
    if (e.offset < previous + format::kChunkOverhead || e.offset >= summary_offset_)
      r.fail_at(entry_at, "chunk offset out of order");
    previous = e.offset;
    if (static_cast<std::int64_t>(next_tick) + e.frames > format::kMaxTicks)
      r.fail_at(entry_at, "too many frames");
    next_tick += e.frames;
  }
  if (!r.at_end()) r.fail("unexpected bytes after the index");
  frame_count_ = next_tick;
}

void ReplayReader::read_chunk(int index, std::vector<Frame>& frames, std::vector<Shot>& shots,
                              std::vector<Death>& deaths) {
  const ChunkEntry& e = chunks_.at(index);
  const std::uint64_t end = index + 1 < chunk_count() ? chunks_[index + 1].offset : summary_offset_;
  const auto payload = read_chunk_payload(e.offset, end, format::kTicksTag, "tick");
  ByteReader r(payload, e.offset + 8, path_);
  const std::uint64_t at = r.offset();
  if (r.varint() != static_cast<std::uint64_t>(e.first_tick) ||
      r.varint() != static_cast<std::uint64_t>(e.frames))
    r.fail_at(at, "tick chunk disagrees with the index");
  // Every frame record takes at least three bytes: a frame count larger than
  // the payload allows is damage, caught before allocating the frames.
  if (static_cast<std::uint64_t>(e.frames) * 3 > r.remaining() + 3)
    r.fail_at(at, "more frames than the chunk can hold");
  FrameCodec codec(static_cast<int>(meta_.units.size()), q_, meta_.dt, version_);
  frames.resize(e.frames);
  for (int k = 0; k < e.frames; ++k)
    codec.decode(r, k == 0, e.first_tick + k, frames[k], shots, deaths);
  if (!r.at_end()) r.fail("unexpected bytes after the last frame of the chunk");
}

const Frame& ReplayReader::frame(int tick) {
  if (tick < 0 || tick >= frame_count_)
    throw std::out_of_range("replay: tick " + std::to_string(tick) + " out of range");
  const auto it = std::upper_bound(chunks_.begin(), chunks_.end(), tick,
                                   [](int t, const ChunkEntry& e) { return t < e.first_tick; });
  const int index = static_cast<int>(it - chunks_.begin()) - 1;
  if (index != cached_chunk_) {
    cached_chunk_ = -1;
    scratch_shots_.clear();
    scratch_deaths_.clear();
    read_chunk(index, cached_frames_, scratch_shots_, scratch_deaths_);
    cached_chunk_ = index;
  }
  return cached_frames_[tick - chunks_[index].first_tick];
}

Replay load_replay(const std::string& path, Quantisation* grid) {
  ReplayReader reader(path);
  if (grid) *grid = reader.quantisation();
  Replay replay;
  replay.meta = reader.metadata();
  replay.summary = reader.summary();
  std::vector<Frame> chunk;
  std::vector<std::uint8_t> died;
  const int units = static_cast<int>(replay.meta.units.size());
  for (int c = 0; c < reader.chunk_count(); ++c) {
    const std::size_t deaths_before = replay.deaths.size();
    reader.read_chunk(c, chunk, replay.shots, replay.deaths);
    // Each chunk decodes on its own; what joins them is checked here: no unit
    // comes back to life, and a unit leaves only by a death event.
    std::size_t d = deaths_before;
    for (Frame& f : chunk) {
      died.assign(units, 0);
      for (; d < replay.deaths.size() && replay.deaths[d].tick == f.tick; ++d)
        died[replay.deaths[d].unit] = 1;
      for (int i = 0; i < units; ++i) {
        const bool before = replay.frames.empty() ? true : replay.frames.back().alive[i] != 0;
        if ((f.alive[i] != 0) != (before && !died[i]))
          throw ReplayError(path, reader.chunk_offset(c),
                            "unit " + std::to_string(i) + "'s alive flag at tick " +
                                std::to_string(f.tick) + " disagrees with the ticks before it");
      }
      replay.frames.push_back(std::move(f));
    }
  }
  std::array<int, kSides> alive{};
  for (int i = 0; i < units; ++i) alive[replay.meta.units[i].side] += replay.frames.back().alive[i];
  if (alive != replay.summary.alive)
    throw ReplayError(path, reader.summary_offset(),
                      "the summary's units alive disagree with the last tick");
  if (replay.summary.ticks > replay.meta.tick_limit)
    throw ReplayError(path, reader.summary_offset(), "more ticks than the tick limit");
  return replay;
}

}  // namespace micro3d::replay
