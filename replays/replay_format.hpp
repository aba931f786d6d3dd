#pragma once
// The constants of the file layout (docs/REPLAY_FORMAT.md) and the codecs of
// its non-frame chunks, shared by the writer and the reader.
#include <array>
#include <cstdint>
#include <string>

#include "replays/byte_io.hpp"
#include "replays/quantisation.hpp"
#include "replays/replay.hpp"

namespace micro3d::replay::format {

// PNG-style: a non-ASCII first byte, then CR LF, ^Z and LF, so a file that
// went through a text-mode transfer is recognised as damaged.
inline constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', '3', 'R', '\r', '\n', 0x1A, '\n'};
inline constexpr std::array<std::uint8_t, 4> kFooterMagic = {'M', '3', 'R', 'E'};
inline constexpr std::uint32_t kVersion = 3;
// The oldest version this reader still reads (1: sides without a label).
inline constexpr std::uint32_t kOldestVersion = 1;
// The first version whose positions are predicted from tracked intervals
// (docs/REPLAY_FORMAT.md, "Predictors"); before it, last + D(v).
inline constexpr std::uint32_t kTrackedPositionVersion = 3;
inline constexpr int kHeaderBytes = 16;    // magic, version, CRC
inline constexpr int kFooterBytes = 16;    // index offset, magic, CRC
inline constexpr int kChunkOverhead = 12;  // tag, length, CRC

inline constexpr std::uint32_t tag(const char (&t)[5]) {
  return static_cast<std::uint32_t>(t[0]) | static_cast<std::uint32_t>(t[1]) << 8 |
         static_cast<std::uint32_t>(t[2]) << 16 | static_cast<std::uint32_t>(t[3]) << 24;
}
inline constexpr std::uint32_t kMetaTag = tag("META");
inline constexpr std::uint32_t kTicksTag = tag("TICK");
inline constexpr std::uint32_t kSummaryTag = tag("SUMM");
inline constexpr std::uint32_t kIndexTag = tag("INDX");

// Bounds a reader enforces before it allocates anything. A chunk decodes to
// frames x units values, so both are bounded: with the key frame's cost of at
// least 11 bytes a unit, a file can make a reader allocate at most about
// 2500 times its own size (a real skirmish: about 25 times).
inline constexpr int kMaxUnits = 1 << 16;
inline constexpr int kMaxChunkFrames = 256;
inline constexpr int kMaxTypes = 1 << 16;
inline constexpr int kMaxTicks = 1 << 30;

struct ChunkEntry {
  int first_tick = 0;
  int frames = 0;
  std::uint64_t offset = 0;  // of the chunk's tag
};

void encode_metadata(const Metadata& meta, const Quantisation& q, int chunk_frames,
                     ByteWriter& out);
// `version` is the file's (kOldestVersion..kVersion).
void decode_metadata(ByteReader& in, std::uint32_t version, Metadata& meta, Quantisation& q,
                     int& chunk_frames);
void encode_summary(const Summary& s, ByteWriter& out);
void decode_summary(ByteReader& in, Summary& s);

}  // namespace micro3d::replay::format
