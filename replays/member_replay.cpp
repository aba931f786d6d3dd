#include "replays/member_replay.hpp"

#include "replays/behaviour.hpp"
#include "replays/replay_reader.hpp"

namespace micro3d::replay {

SideResult side_result(const Summary& s, int side) {
  const int other = 1 - side;
  SideResult r;
  r.damage_done = s.total_hp[other] > 0 ? s.damage_dealt[side] / s.total_hp[other] : 0.0;
  r.survival = s.total_hp[side] > 0 ? 1.0 - s.damage_dealt[other] / s.total_hp[side] : 1.0;
  return r;
}

MemberReplay member_replay_of(const Metadata& meta, const Summary& summary, int side) {
  MemberReplay r;
  r.has_member = meta.member.present;
  r.role = meta.member.role;
  r.member = meta.member.id;
  r.member_damage_done = meta.member.damage_done;
  r.member_survival = meta.member.survival;
  r.scenario = meta.scenario;
  r.side = side;
  r.result = side_result(summary, side);
  return r;
}

MemberReplay read_member_replay(const std::string& path, int side) {
  const ReplayReader reader(path);
  MemberReplay r = member_replay_of(reader.metadata(), reader.summary(), side);
  r.path = path;
  return r;
}

std::string behaviour_label(const std::string& path, int side) {
  return analyse_behaviour(load_replay(path)).sides[side].label;
}

}  // namespace micro3d::replay
