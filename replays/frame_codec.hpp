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
  // `version`: the file's format version, which chooses the position
  // predictor (format::kTrackedPositionVersion onwards: tracked intervals).
  FrameCodec(int units, const Quantisation& q, double dt, std::uint32_t version);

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

  // Version 3's position predictor (docs/REPLAY_FORMAT.md, "Predictors"):
  // per unit and axis, where the true position can lie, in sub-steps of
  // 2^-kSubBits position steps. `loose` widens by the velocity grid's
  // rounding each tick, so it holds the truth; `tight` assumes the stored
  // velocity exact (a climb at the climb rate, level flight, a stop), and
  // locks onto the phase of a motion the grid cannot represent exactly.
  struct Track {
    std::int64_t loose_lo = 0, loose_hi = 0, tight_lo = 0, tight_hi = 0;
  };
  static constexpr int kSubBits = 8;

  std::array<std::int64_t, kChannels> quantised(const Frame& frame, int unit) const;
  std::int64_t predict(int channel, int unit) const;
  // The position's prediction from this frame's quantised velocity `v` on
  // the same axis, by the file version's rule (nullopt: a velocity too
  // large, from a damaged file); `moved` receives the unit's track carried
  // over the tick, for observe_position (tracked versions only).
  std::optional<std::int64_t> predict_position(int axis, int unit, std::int64_t v,
                                               Track& moved) const;
  void observe_position(int axis, int unit, const Track& moved, std::int64_t z);
  void reset_tracks(int unit, const std::array<std::int64_t, kChannels>& now);
  int bits_of(int channel) const;
  std::optional<std::int64_t> displacement(std::int64_t velocity) const;
  void shift(int unit, const std::array<std::int64_t, kChannels>& now);
  void to_frame(int tick, Frame& frame) const;

  int units_;
  Quantisation q_;
  bool tracked_;                          // version 3 onwards: the tracked position predictor
  double displacement_per_velocity_;      // position steps per velocity step over one tick
  double sub_displacement_per_velocity_;  // the same in sub-steps (exactly 2^kSubBits times)
  std::int64_t loose_margin_;             // the loose track's widening per tick, in sub-steps
  std::vector<std::array<Track, 3>> tracks_;
  std::array<std::vector<std::int64_t>, kChannels> last_, before_;  // the previous two frames
  std::vector<std::uint8_t> alive_;                                 // after the previous frame
  std::vector<std::uint8_t> alive_before_;  // scratch: alive_ as the current frame began
  std::array<std::int64_t, kSides> im_cell_{-1, -1};
  std::vector<std::int64_t> residuals_;  // scratch of encode()
  std::vector<std::uint8_t> mask_;       // scratch of decode()
  std::array<std::array<std::int64_t, 3>, kSides> im_target_{};
};

}  // namespace micro3d::replay
