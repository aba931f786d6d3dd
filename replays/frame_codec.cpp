#include "replays/frame_codec.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "replays/replay_format.hpp"

namespace micro3d::replay {
namespace {

constexpr std::int64_t kLimit = static_cast<std::int64_t>(kMaxQuantised);

std::int64_t checked_quantise(double x, int bits, const char* what) {
  const double scaled = x * grid_scale(bits);
  if (!(std::fabs(scaled) < kMaxQuantised))
    throw std::invalid_argument(std::string("replay writer: ") + what +
                                " is not finite or too large");
  return quantise(x, bits);
}

// residual + prediction without signed overflow; a result past 2^53 can only
// come from a damaged file.
std::int64_t add_checked(ByteReader& in, std::uint64_t at, std::int64_t prediction,
                         std::int64_t residual) {
  const std::int64_t v = static_cast<std::int64_t>(static_cast<std::uint64_t>(prediction) +
                                                   static_cast<std::uint64_t>(residual));
  if (v >= kLimit || v <= -kLimit) in.fail_at(at, "value out of range");
  return v;
}

}  // namespace

// Position steps a unit moves in one tick at quantised velocity `v`; nullopt
// when a damaged file makes it absurd.
std::optional<std::int64_t> FrameCodec::displacement(std::int64_t v) const {
  const double d = static_cast<double>(v) * displacement_per_velocity_;
  if (!(std::fabs(d) < kMaxQuantised)) return std::nullopt;
  return std::llround(d);  // independent of the rounding mode, as the format requires
}

FrameCodec::FrameCodec(int units, const Quantisation& q, double dt, std::uint32_t version)
    : units_(units),
      q_(q),
      tracked_(version >= format::kTrackedPositionVersion),
      displacement_per_velocity_(dt * grid_scale(q.position_bits) * grid_step(q.velocity_bits)),
      // Scalings by powers of two: exact (an infinite K stays infinite, and
      // the first displacement is then refused as before).
      sub_displacement_per_velocity_(displacement_per_velocity_ * grid_scale(kSubBits)),
      // Half a velocity step's displacement (K / 2 steps), rounded, plus one
      // sub-step for the rounding of each tick's displacement; capped so
      // that no sum of the track overflows 64 bits.
      loose_margin_(std::llround(std::fmin(displacement_per_velocity_ * grid_scale(kSubBits - 1),
                                           kMaxQuantised / 2)) +
                    1) {
  for (auto& c : last_) c.assign(units, 0);
  for (auto& c : before_) c.assign(units, 0);
  alive_.assign(units, 1);
  tracks_.assign(units, {});
}

int FrameCodec::alive_count() const {
  return static_cast<int>(std::count(alive_.begin(), alive_.end(), 1));
}

int FrameCodec::bits_of(int channel) const {
  switch (channel) {
    case kVx:
    case kVy:
    case kVz:
      return q_.velocity_bits;
    case kPx:
    case kPy:
    case kPz:
      return q_.position_bits;
    case kHx:
    case kHy:
    case kHz:
      return q_.heading_bits;
    case kHp:
      return q_.hp_bits;
    default:
      return q_.cooldown_bits;
  }
}

// Velocity, heading and cooldown change smoothly: extrapolate the last two
// frames. hp changes only when hit: repeat it. Position follows this tick's
// velocity exactly in the simulator, so it is predicted from it (the caller
// passes the velocity already coded).
std::int64_t FrameCodec::predict(int channel, int i) const {
  const std::int64_t a = last_[channel][i], b = before_[channel][i];
  if (channel == kHp) return a;
  const std::int64_t linear = 2 * a - b;
  if (channel == kCooldown) return std::clamp<std::int64_t>(linear, 0, 1ll << q_.cooldown_bits);
  return linear;
}

// Every quantity below is an int64 sub-step count: positions are below
// 2^53 steps, so below 2^61 sub-steps; a displacement is below 2^53
// sub-steps and the loose margin at most 2^52 + 1, so no sum reaches 2^63.
std::optional<std::int64_t> FrameCodec::predict_position(int axis, int i, std::int64_t v,
                                                         Track& moved) const {
  if (!tracked_) {  // versions 1 and 2: last + D(v)
    const std::optional<std::int64_t> d = displacement(v);
    if (!d) return std::nullopt;
    return last_[kPx + axis][i] + *d;
  }
  const double d = static_cast<double>(v) * sub_displacement_per_velocity_;
  if (!(std::fabs(d) < kMaxQuantised)) return std::nullopt;
  const std::int64_t ds = std::llround(d);  // independent of the rounding mode
  const Track& t = tracks_[i][axis];
  moved.loose_lo = t.loose_lo + ds - loose_margin_;
  moved.loose_hi = t.loose_hi + ds + loose_margin_;
  moved.tight_lo = std::max(t.tight_lo + ds - 1, moved.loose_lo);
  moved.tight_hi = std::min(t.tight_hi + ds + 1, moved.loose_hi);
  if (moved.tight_lo > moved.tight_hi)  // the velocity was not exact: fall back on loose
    moved.tight_lo = moved.loose_lo, moved.tight_hi = moved.loose_hi;
  // The tight track's midpoint, rounded half up (a floor shift, C++20).
  return (moved.tight_lo + moved.tight_hi + (std::int64_t{1} << kSubBits)) >> (kSubBits + 1);
}

// The stored position z says the truth is within half a step of it.
void FrameCodec::observe_position(int axis, int i, const Track& moved, std::int64_t z) {
  const std::int64_t half = std::int64_t{1} << (kSubBits - 1);
  const std::int64_t lo = z * (std::int64_t{1} << kSubBits) - half;
  const std::int64_t hi = z * (std::int64_t{1} << kSubBits) + half;
  Track& t = tracks_[i][axis];
  t.loose_lo = std::max(moved.loose_lo, lo), t.loose_hi = std::min(moved.loose_hi, hi);
  if (t.loose_lo > t.loose_hi) t.loose_lo = lo, t.loose_hi = hi;
  t.tight_lo = std::max(moved.tight_lo, t.loose_lo),
  t.tight_hi = std::min(moved.tight_hi, t.loose_hi);
  if (t.tight_lo > t.tight_hi) t.tight_lo = t.loose_lo, t.tight_hi = t.loose_hi;
}

// A key frame: nothing known but the stored positions.
void FrameCodec::reset_tracks(int i, const std::array<std::int64_t, kChannels>& now) {
  const std::int64_t half = std::int64_t{1} << (kSubBits - 1);
  for (int axis = 0; axis < 3; ++axis) {
    const std::int64_t z = now[kPx + axis] * (std::int64_t{1} << kSubBits);
    tracks_[i][axis] = {z - half, z + half, z - half, z + half};
  }
}

void FrameCodec::shift(int i, const std::array<std::int64_t, kChannels>& now) {
  for (int c = 0; c < kChannels; ++c) {
    before_[c][i] = last_[c][i];
    last_[c][i] = now[c];
  }
}

// A record: [alive bits (key frames)] shots, deaths, influence-map
// targets, the units' values (docs/REPLAY_FORMAT.md, "Frame records").
void FrameCodec::encode(const Frame& f, std::span<const Shot> shots, std::span<const Death> deaths,
                        bool key, ByteWriter& out) {
  if (f.unit_count() != units_) throw std::invalid_argument("replay writer: frame unit count");
  if (key) write_alive_bits(out);
  alive_before_ = alive_;
  write_events(f, shots, deaths, out);
  write_im_targets(f, key, out);
  if (key)
    write_key_units(f, out);
  else
    write_delta_units(f, out);
}

void FrameCodec::write_alive_bits(ByteWriter& out) const {
  for (int byte = 0; byte < (units_ + 7) / 8; ++byte) {
    std::uint8_t bits = 0;
    for (int k = 0; k < 8 && byte * 8 + k < units_; ++k)
      bits |= static_cast<std::uint8_t>(alive_[byte * 8 + k] << k);
    out.u8(bits);
  }
}

// Shots between units alive as the tick began, then deaths (which update
// alive_); the frame's alive flags must agree.
void FrameCodec::write_events(const Frame& f, std::span<const Shot> shots,
                              std::span<const Death> deaths, ByteWriter& out) {
  out.varint(shots.size());
  for (const Shot& s : shots) {
    // A shot at a dead unit is a wasted one (weapons.targeting closest-ever:
    // the record holder may have died), and takes nothing off.
    if (s.shooter < 0 || s.shooter >= units_ || s.target < 0 || s.target >= units_ ||
        !alive_before_[s.shooter] || (!alive_before_[s.target] && s.damage != 0))
      throw std::invalid_argument("replay writer: shot by a unit not alive, or damage to one");
    out.varint(s.shooter);
    out.varint(s.target);
    out.svarint(checked_quantise(s.damage, q_.hp_bits, "shot damage"));
  }
  out.varint(deaths.size());
  for (const Death& d : deaths) {
    if (d.unit < 0 || d.unit >= units_ || !alive_[d.unit])
      throw std::invalid_argument("replay writer: death of a unit not alive");
    alive_[d.unit] = 0;
    out.varint(d.unit);
  }
  for (int i = 0; i < units_; ++i)
    if ((f.alive[i] != 0) != (alive_[i] != 0))
      throw std::invalid_argument("replay writer: alive flags disagree with the deaths");
}

// Each side's cell and target: always in a key frame, else only when
// changed, after a byte of flags saying which.
void FrameCodec::write_im_targets(const Frame& f, bool key, ByteWriter& out) {
  std::array<std::array<std::int64_t, 4>, kSides> im{};
  std::uint8_t changed = 0;
  for (int s = 0; s < kSides; ++s) {
    im[s][0] = f.im_cell[s];
    for (int a = 0; a < 3; ++a)
      im[s][a + 1] = checked_quantise(f.im_target[s][a], q_.position_bits, "target");
    if (im[s][0] != im_cell_[s] ||
        !std::equal(im_target_[s].begin(), im_target_[s].end(), im[s].begin() + 1))
      changed |= static_cast<std::uint8_t>(1 << s);
  }
  if (!key) out.u8(changed);
  for (int s = 0; s < kSides; ++s) {
    if (key || (changed >> s & 1)) {
      for (std::int64_t v : im[s]) out.svarint(v);
      im_cell_[s] = im[s][0];
      std::copy(im[s].begin() + 1, im[s].end(), im_target_[s].begin());
    }
  }
}

std::array<std::int64_t, FrameCodec::kChannels> FrameCodec::quantised(const Frame& f, int i) const {
  const std::array<const std::vector<double>*, kChannels> source = {
      &f.vx, &f.vy, &f.vz, &f.px, &f.py, &f.pz, &f.hx, &f.hy, &f.hz, &f.hp, &f.cooldown};
  std::array<std::int64_t, kChannels> now{};
  for (int c = 0; c < kChannels; ++c)
    now[c] = checked_quantise((*source[c])[i], bits_of(c), "unit value");
  return now;
}

// Absolute values of every unit, the dead ones' as they died, so that a
// chunk decodes on its own. No history before a key frame: the next
// prediction extrapolates nothing.
void FrameCodec::write_key_units(const Frame& f, ByteWriter& out) {
  for (int i = 0; i < units_; ++i) {
    if (!alive_before_[i]) {
      for (int c = 0; c < kChannels; ++c) out.svarint(last_[c][i]);
      continue;
    }
    const std::array<std::int64_t, kChannels> now = quantised(f, i);
    for (int c = 0; c < kChannels; ++c) out.svarint(now[c]);
    for (int c = 0; c < kChannels; ++c) last_[c][i] = now[c];
    shift(i, now);
    reset_tracks(i, now);
  }
}

// The residuals of the units alive as the tick began. Most are zero
// (straight flight, hp and cooldown untouched): one bit per residual says
// which are stored.
void FrameCodec::write_delta_units(const Frame& f, ByteWriter& out) {
  residuals_.clear();
  for (int i = 0; i < units_; ++i) {
    if (!alive_before_[i]) continue;
    const std::array<std::int64_t, kChannels> now = quantised(f, i);
    for (int c = 0; c < kChannels; ++c) {
      std::int64_t prediction = predict(c, i);
      if (c >= kPx && c <= kPz) {
        const int axis = c - kPx;
        Track moved;
        const std::optional<std::int64_t> p = predict_position(axis, i, now[kVx + axis], moved);
        if (!p) throw std::invalid_argument("replay writer: velocity too large for the format");
        prediction = *p;
        if (tracked_) observe_position(axis, i, moved, now[c]);
      }
      residuals_.push_back(now[c] - prediction);
    }
    shift(i, now);
  }
  const std::size_t mask_at = out.size();
  out.bytes().resize(mask_at + (residuals_.size() + 7) / 8, 0);
  for (std::size_t k = 0; k < residuals_.size(); ++k)
    if (residuals_[k] != 0) out.bytes()[mask_at + k / 8] |= static_cast<std::uint8_t>(1 << (k % 8));
  for (std::int64_t r : residuals_)
    if (r != 0) out.svarint(r);
}

void FrameCodec::decode(ByteReader& in, bool key, int tick, Frame& f, std::vector<Shot>& shots,
                        std::vector<Death>& deaths) {
  if (key) read_alive_bits(in);
  alive_before_ = alive_;
  read_events(in, tick, shots, deaths);
  read_im_targets(in, key);
  std::span<const std::uint8_t> mask;
  if (!key) mask = read_residual_mask(in);
  std::size_t k = 0;  // the next residual's bit in `mask`
  for (int i = 0; i < units_; ++i)
    if (key || alive_before_[i]) read_unit(in, key, i, mask, k);
  to_frame(tick, f);
}

void FrameCodec::read_alive_bits(ByteReader& in) {
  for (int byte = 0; byte < (units_ + 7) / 8; ++byte) {
    const std::uint64_t at = in.offset();
    const std::uint8_t bits = in.u8();
    for (int k = 0; k < 8; ++k) {
      const int i = byte * 8 + k;
      if (i >= units_) {
        if (bits >> k & 1) in.fail_at(at, "alive bit set for a unit that does not exist");
        continue;
      }
      alive_[i] = bits >> k & 1;
    }
  }
}

void FrameCodec::read_events(ByteReader& in, int tick, std::vector<Shot>& shots,
                             std::vector<Death>& deaths) {
  const std::int64_t shot_count = in.count(0, units_, "shot count");
  for (std::int64_t k = 0; k < shot_count; ++k) {
    const std::uint64_t at = in.offset();
    Shot s;
    s.tick = tick;
    s.shooter = static_cast<int>(in.count(0, units_ - 1, "shooter"));
    s.target = static_cast<int>(in.count(0, units_ - 1, "target"));
    if (!alive_before_[s.shooter]) in.fail_at(at, "shot by a unit that is not alive");
    const std::uint64_t damage_at = in.offset();
    const std::int64_t damage = in.svarint();
    if (damage < 0 || damage >= kLimit) in.fail_at(damage_at, "shot damage out of range");
    if (!alive_before_[s.target] && damage != 0)
      in.fail_at(at, "shot damage to a unit that is not alive");
    s.damage = dequantise(damage, q_.hp_bits);
    shots.push_back(s);
  }
  const std::int64_t death_count = in.count(0, units_, "death count");
  for (std::int64_t k = 0; k < death_count; ++k) {
    const std::uint64_t at = in.offset();
    const int unit = static_cast<int>(in.count(0, units_ - 1, "dead unit"));
    if (!alive_[unit]) in.fail_at(at, "death of a unit that is not alive");
    alive_[unit] = 0;
    deaths.push_back({tick, unit});
  }
}

void FrameCodec::read_im_targets(ByteReader& in, bool key) {
  std::uint8_t changed = 0x3;
  if (!key) {
    const std::uint64_t at = in.offset();
    changed = in.u8();
    if (changed > 0x3) in.fail_at(at, "unknown influence-map flags");
  }
  for (int s = 0; s < kSides; ++s) {
    if (!(changed >> s & 1)) continue;
    std::array<std::int64_t, 4> v{};
    const std::uint64_t cell_at = in.offset();
    for (auto& x : v) {
      const std::uint64_t at = in.offset();
      x = in.svarint();
      if (x >= kLimit || x <= -kLimit) in.fail_at(at, "influence-map target out of range");
    }
    if (v[0] < -1 || v[0] > 0x7FFFFFFF) in.fail_at(cell_at, "influence-map cell out of range");
    im_cell_[s] = v[0];
    std::copy(v.begin() + 1, v.end(), im_target_[s].begin());
  }
}

// One bit per residual of the units alive as the tick began (all their
// channels); bits past the last residual must be clear.
std::span<const std::uint8_t> FrameCodec::read_residual_mask(ByteReader& in) {
  std::size_t stored = 0;
  for (int i = 0; i < units_; ++i) stored += alive_before_[i] ? kChannels : 0;
  const std::uint64_t mask_at = in.offset();
  const std::size_t bytes = (stored + 7) / 8;
  if (bytes > in.remaining()) in.fail("truncated residual mask");
  mask_.resize(bytes);
  for (auto& b : mask_) b = in.u8();
  if (stored % 8 && (mask_.back() >> (stored % 8)))
    in.fail_at(mask_at + bytes - 1, "residual mask has bits past its last residual");
  return mask_;
}

// Unit i's values: absolute in a key frame, else prediction plus the
// residual the mask says is stored (bit k onwards), or plus zero.
void FrameCodec::read_unit(ByteReader& in, bool key, int i, std::span<const std::uint8_t> mask,
                           std::size_t& k) {
  std::array<std::int64_t, kChannels> now{};
  Track moved;  // this axis's track over the tick (tracked positions)
  for (int c = 0; c < kChannels; ++c) {
    const std::uint64_t at = in.offset();
    std::int64_t residual = 0;
    std::int64_t prediction = 0;
    if (key) {
      residual = in.svarint();
    } else {
      if (mask[k / 8] >> (k % 8) & 1) {
        residual = in.svarint();
        if (residual == 0) in.fail_at(at, "a residual marked as stored is zero");
      }
      ++k;
      prediction = predict(c, i);
      if (c >= kPx && c <= kPz) {
        const int axis = c - kPx;
        const std::optional<std::int64_t> p = predict_position(axis, i, now[kVx + axis], moved);
        if (!p) in.fail_at(at, "velocity out of range");
        prediction = *p;
      }
    }
    now[c] = add_checked(in, at, prediction, residual);
    if (tracked_ && !key && c >= kPx && c <= kPz) observe_position(c - kPx, i, moved, now[c]);
  }
  if (key) {
    for (int c = 0; c < kChannels; ++c) last_[c][i] = now[c];
    reset_tracks(i, now);
  }
  shift(i, now);
}

void FrameCodec::to_frame(int tick, Frame& f) const {
  f.resize(units_);
  f.tick = tick;
  std::array<std::vector<double>*, kChannels> dest = {&f.vx, &f.vy, &f.vz, &f.px, &f.py,      &f.pz,
                                                      &f.hx, &f.hy, &f.hz, &f.hp, &f.cooldown};
  for (int c = 0; c < kChannels; ++c)
    for (int i = 0; i < units_; ++i) (*dest[c])[i] = dequantise(last_[c][i], bits_of(c));
  f.alive = alive_;
  for (int s = 0; s < kSides; ++s) {
    f.im_cell[s] = static_cast<int>(im_cell_[s]);
    for (int a = 0; a < 3; ++a) f.im_target[s][a] = dequantise(im_target_[s][a], q_.position_bits);
  }
}

}  // namespace micro3d::replay
