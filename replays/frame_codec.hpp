#pragma once
// The tick records of the format (docs/REPLAY_FORMAT.md, "Frame records"):
// each value is predicted from the previous frames and only the residual is
// stored, as a zigzag varint. A key frame stores absolute values so that every
// chunk decodes on its own. The encoder and the decoder share this state, so
// they cannot disagree on a prediction.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "replays/byte_io.hpp"
#include "replays/quantisation.hpp"
#include "replays/replay.hpp"

namespace micro3d::replay {

class FrameCodec {
 public:
  FrameCodec(int units, const Quantisation& q, double dt);

  // Appends the record of `frame` (whose tick follows the previous frame's)
  // and its events. Values of units dead before this tick are not stored:
  // they keep the values they had when they died.
  void encode(const Frame& frame, std::span<const Shot> shots, std::span<const Death> deaths,
              bool key, ByteWriter& out);

  // Reads one record into `frame` (tick `tick`), appending its events.
  // Throws ReplayError for anything inconsistent.
  void decode(ByteReader& in, bool key, int tick, Frame& frame, std::vector<Shot>& shots,
              std::vector<Death>& deaths);

  // Number of units alive after the last frame coded.
  int alive_count() const;

 private:
  enum Channel { kVx, kVy, kVz, kPx, kPy, kPz, kHx, kHy, kHz, kHp, kCooldown, kChannels };

  // The steps of a record, in its order (encode and decode mirror each other).
  void write_alive_bits(ByteWriter& out) const;
  void write_events(const Frame& frame, std::span<const Shot> shots, std::span<const Death> deaths,
                    ByteWriter& out);
  void write_im_targets(const Frame& frame, bool key, ByteWriter& out);
  void write_key_units(const Frame& frame, ByteWriter& out);
  void write_delta_units(const Frame& frame, ByteWriter& out);
  void read_alive_bits(ByteReader& in);
  void read_events(ByteReader& in, int tick, std::vector<Shot>& shots, std::vector<Death>& deaths);
  void read_im_targets(ByteReader& in, bool key);
  std::span<const std::uint8_t> read_residual_mask(ByteReader& in);
  void read_unit(ByteReader& in, bool key, int unit, std::span<const std::uint8_t> mask,
                 std::size_t& mask_bit);

  std::array<std::int64_t, kChannels> quantised(const Frame& frame, int unit) const;
  std::int64_t predict(int channel, int unit) const;
  int bits_of(int channel) const;
  std::optional<std::int64_t> displacement(std::int64_t velocity) const;
  void shift(int unit, const std::array<std::int64_t, kChannels>& now);
  void to_frame(int tick, Frame& frame) const;

  int units_;
  Quantisation q_;
  double displacement_per_velocity_;  // position steps per velocity step over one tick
  std::array<std::vector<std::int64_t>, kChannels> last_, before_;  // the previous two frames
  std::vector<std::uint8_t> alive_;                                 // after the previous frame
  std::vector<std::uint8_t> alive_before_;  // scratch: alive_ as the current frame began
  std::array<std::int64_t, kSides> im_cell_{-1, -1};
  std::vector<std::int64_t> residuals_;  // scratch of encode()
  std::vector<std::uint8_t> mask_;       // scratch of decode()
  std::array<std::array<std::int64_t, 3>, kSides> im_target_{};
};

}  // namespace micro3d::replay
