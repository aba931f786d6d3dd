#include "replays/replay_format.hpp"

#include <set>
#include <stdexcept>

namespace micro3d::replay::format {

void encode_metadata(const Metadata& m, const Quantisation& q, int chunk_frames, ByteWriter& out) {
  out.string(m.program);
  out.string(m.scenario);
  out.u64(m.seed);
  out.f64(m.dt);
  out.varint(m.tick_limit);
  for (double v : m.world_min) out.f64(v);
  for (double v : m.world_max) out.f64(v);
  for (int bits : {q.position_bits, q.velocity_bits, q.heading_bits, q.hp_bits, q.cooldown_bits})
    out.varint(bits);
  out.varint(chunk_frames);
  out.varint(m.types.size());
  for (const UnitTypeInfo& t : m.types) {
    out.string(t.name);
    for (double v : {t.max_hp, t.max_speed, t.weapon_range, t.weapon_cooldown, t.damage_per_attack})
      out.f64(v);
  }
  out.varint(m.units.size());
  for (const UnitInfo& u : m.units) {
    out.varint(u.type);
    out.u8(static_cast<std::uint8_t>(u.side));
  }
  for (const SideInfo& s : m.sides) {
    out.string(s.name);
    out.string(s.controller);
    out.string(s.controller_text);
    out.string(s.label);
  }
  out.u8(m.member.present ? 1 : 0);
  if (m.member.present) {
    out.string(m.member.run);
    out.string(m.member.role);
    out.u64(m.member.id);
    out.f64(m.member.damage_done);
    out.f64(m.member.survival);
    out.varint(m.member.front_index);
    out.varint(m.member.front_size);
    out.u8(static_cast<std::uint8_t>(m.member.side));
  }
  out.varint(m.inputs.size());
  for (const auto& [name, text] : m.inputs) {
    out.string(name);
    out.string(text);
  }
}

void decode_metadata(ByteReader& in, std::uint32_t version, Metadata& m, Quantisation& q,
                     int& chunk_frames) {
  m.program = in.string();
  m.scenario = in.string();
  m.seed = in.u64();
  {
    const std::uint64_t at = in.offset();
    m.dt = in.f64();
    if (!(m.dt > 0)) in.fail_at(at, "dt must be positive");
  }
  m.tick_limit = static_cast<int>(in.count(0, kMaxTicks, "tick limit"));
  for (double& v : m.world_min) v = in.f64();
  for (double& v : m.world_max) v = in.f64();
  for (int* bits :
       {&q.position_bits, &q.velocity_bits, &q.heading_bits, &q.hp_bits, &q.cooldown_bits})
    *bits = static_cast<int>(in.count(0, Quantisation::kMaxBits, "quantisation bits"));
  chunk_frames = static_cast<int>(in.count(1, kMaxChunkFrames, "frames per chunk"));
  const std::uint64_t types_at = in.offset();
  const int types = static_cast<int>(in.count(1, kMaxTypes, "unit type count"));
  // Each type takes at least 41 bytes (a name length and five numbers).
  if (static_cast<std::uint64_t>(types) * 41 > in.remaining())
    in.fail_at(types_at, "unit type count larger than the metadata");
  m.types.resize(types);
  for (UnitTypeInfo& t : m.types) {
    t.name = in.string();
    for (double* v :
         {&t.max_hp, &t.max_speed, &t.weapon_range, &t.weapon_cooldown, &t.damage_per_attack}) {
      const std::uint64_t at = in.offset();
      *v = in.f64();
      if (*v < 0) in.fail_at(at, "negative unit type value");
    }
  }
  const std::uint64_t units_at = in.offset();
  const int units = static_cast<int>(in.count(1, kMaxUnits, "unit count"));
  // Each unit takes at least two bytes: a count larger than what is left is damage.
  if (static_cast<std::uint64_t>(units) * 2 > in.remaining())
    in.fail_at(units_at, "unit count larger than the metadata");
  m.units.resize(units);
  int previous_side = 0;
  for (UnitInfo& u : m.units) {
    const std::uint64_t at = in.offset();
    u.type = static_cast<int>(in.count(0, types - 1, "unit type"));
    u.side = in.u8();
    if (u.side >= kSides || u.side < previous_side)
      in.fail_at(at, "units must be side 0 first, then side 1");
    previous_side = u.side;
  }
  for (SideInfo& s : m.sides) {
    s.name = in.string();
    s.controller = in.string();
    s.controller_text = in.string();
    s.label = version >= 2 ? in.string() : std::string();
  }
  const std::uint64_t member_at = in.offset();
  const std::uint8_t present = in.u8();
  if (present > 1) in.fail_at(member_at, "bad member flag");
  m.member = {};
  m.member.present = present == 1;
  if (m.member.present) {
    m.member.run = in.string();
    m.member.role = in.string();
    m.member.id = in.u64();
    m.member.damage_done = in.f64();
    m.member.survival = in.f64();
    m.member.front_index = static_cast<int>(in.count(0, 1 << 30, "front index"));
    m.member.front_size = static_cast<int>(in.count(0, 1 << 30, "front size"));
    if (version >= 2) {
      const std::uint64_t side_at = in.offset();
      m.member.side = in.u8();
      if (m.member.side >= kSides) in.fail_at(side_at, "member side must be 0 or 1");
    } else {
      // Version 1 wrote no side: the one side a chromosome drives, else 0.
      m.member.side =
          m.sides[1].controller == "chromosome" && m.sides[0].controller != "chromosome";
    }
  }
  const int inputs = static_cast<int>(in.count(0, 1 << 16, "input count"));
  m.inputs.clear();
  std::set<std::string> names;
  for (int k = 0; k < inputs; ++k) {
    const std::uint64_t at = in.offset();
    std::string name = in.string();
    if (!names.insert(name).second) in.fail_at(at, "duplicate input '" + name + "'");
    m.inputs.emplace_back(std::move(name), in.string());
  }
  if (!in.at_end()) in.fail("unexpected bytes after the metadata");
}

void encode_summary(const Summary& s, ByteWriter& out) {
  out.varint(s.ticks);
  for (int side = 0; side < kSides; ++side) {
    out.varint(s.alive[side]);
    out.f64(s.damage_dealt[side]);
    out.f64(s.total_hp[side]);
  }
  out.svarint(s.winner);
  out.f64(s.damage_done);
  out.f64(s.survival);
}

void decode_summary(ByteReader& in, Summary& s) {
  s.ticks = static_cast<int>(in.count(0, kMaxTicks, "tick count"));
  for (int side = 0; side < kSides; ++side) {
    s.alive[side] = static_cast<int>(in.count(0, kMaxUnits, "alive count"));
    s.damage_dealt[side] = in.f64();
    s.total_hp[side] = in.f64();
  }
  const std::uint64_t at = in.offset();
  const std::int64_t winner = in.svarint();
  if (winner < -1 || winner >= kSides) in.fail_at(at, "bad winner");
  s.winner = static_cast<int>(winner);
  s.damage_done = in.f64();
  s.survival = in.f64();
  if (!in.at_end()) in.fail("unexpected bytes after the summary");
}

}  // namespace micro3d::replay::format
