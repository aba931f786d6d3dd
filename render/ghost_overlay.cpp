#include "render/ghost_overlay.hpp"

#include <algorithm>
#include <array>

#include "render/playback.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

int member_side(const replay::Metadata& meta) {
  return meta.member.present ? meta.member.side & 1 : 0;
}

std::array<int, replay::kSides> side_counts(const replay::Metadata& meta) {
  std::array<int, replay::kSides> n{};
  for (const replay::UnitInfo& u : meta.units) ++n[u.side & 1];
  return n;
}

void refuse(const std::string& a, const std::string& b, const std::string& why) {
  throw BadInput("compare --overlay " + a + " " + b + ": " + why +
                 "; a ghost comparison needs one scenario, seed and set of units");
}

void check_same_setup(const replay::Metadata& a, const std::string& an, const replay::Metadata& b,
                      const std::string& bn) {
  if (a.scenario != b.scenario)
    refuse(an, bn, "scenarios '" + a.scenario + "' and '" + b.scenario + "' differ");
  if (a.seed != b.seed)
    refuse(an, bn,
           "seeds " + std::to_string(a.seed) + " and " + std::to_string(b.seed) + " differ");
  if (a.dt != b.dt) refuse(an, bn, "their ticks differ in length");
  const auto na = side_counts(a), nb = side_counts(b);
  if (na != nb)
    refuse(an, bn,
           "unit counts " + std::to_string(na[0]) + " against " + std::to_string(na[1]) + " and " +
               std::to_string(nb[0]) + " against " + std::to_string(nb[1]) + " differ");
  if (member_side(a) != member_side(b)) refuse(an, bn, "their members play different sides");
}

// The index in `types` of the type named like `t`, appended when missing.
int type_index(std::vector<replay::UnitTypeInfo>& types, const replay::UnitTypeInfo& t) {
  for (std::size_t k = 0; k < types.size(); ++k)
    if (types[k].name == t.name) return static_cast<int>(k);
  types.push_back(t);
  return static_cast<int>(types.size()) - 1;
}

// Copies unit `from` of `src` into slot `to` of `dst` (state vectors sized already).
void copy_unit(const replay::Frame& src, int from, replay::Frame& dst, int to) {
  dst.px[to] = src.px[from], dst.py[to] = src.py[from], dst.pz[to] = src.pz[from];
  dst.vx[to] = src.vx[from], dst.vy[to] = src.vy[from], dst.vz[to] = src.vz[from];
  dst.hx[to] = src.hx[from], dst.hy[to] = src.hy[from], dst.hz[to] = src.hz[from];
  dst.hp[to] = src.hp[from];
  dst.cooldown[to] = src.cooldown[from];
  dst.alive[to] = src.alive[from];
}

}  // namespace

GhostOverlay ghost_overlay(replay::Replay first, const std::string& first_name,
                           const replay::Replay& second, const std::string& second_name) {
  check_same_setup(first.meta, first_name, second.meta, second_name);
  if (first.frames.empty() || second.frames.empty())
    refuse(first_name, second_name, "a replay has no frames");
  const int side = member_side(first.meta);
  GhostOverlay out;
  out.ghost_title = second.meta.member.present ? member_title(second.meta.member)
                                               : replay::side_description(second.meta, side);
  out.host = first;
  replay::Replay& m = out.merged;
  m = std::move(first);
  const int host_units = static_cast<int>(m.meta.units.size());
  out.ghost_first = host_units;

  // The second's member-side units: where each lands in the merged replay.
  std::vector<int> ghosts;  // their indices in `second`
  std::vector<int> slot(second.meta.units.size(), -1);
  for (std::size_t i = 0; i < second.meta.units.size(); ++i) {
    const replay::UnitInfo& u = second.meta.units[i];
    if ((u.side & 1) != side) continue;
    slot[i] = host_units + static_cast<int>(ghosts.size());
    ghosts.push_back(static_cast<int>(i));
    m.meta.units.push_back({type_index(m.meta.types, second.meta.types[u.type]), u.side});
  }
  out.ghost_count = static_cast<int>(ghosts.size());
  const int n = host_units + out.ghost_count;

  // As long as the longer: a skirmish that ended holds its last state.
  const std::size_t host_frames = m.frames.size();
  const std::size_t frames = std::max(host_frames, second.frames.size());
  m.frames.reserve(frames);  // the copies below are of its own last frame
  for (std::size_t t = host_frames; t < frames; ++t) {
    m.frames.push_back(m.frames[host_frames - 1]);
    m.frames.back().tick = static_cast<int>(t);
  }
  for (std::size_t t = 0; t < frames; ++t) {
    replay::Frame& f = m.frames[t];
    const replay::Frame& g = second.frames[std::min(t, second.frames.size() - 1)];
    for (auto* v :
         {&f.px, &f.py, &f.pz, &f.vx, &f.vy, &f.vz, &f.hx, &f.hy, &f.hz, &f.hp, &f.cooldown})
      v->resize(n);
    f.alive.resize(n);
    for (int k = 0; k < out.ghost_count; ++k) copy_unit(g, ghosts[k], f, host_units + k);
  }
  for (const replay::Death& d : second.deaths)
    if (slot[d.unit] >= 0) m.deaths.push_back({d.tick, slot[d.unit]});
  std::stable_sort(m.deaths.begin(), m.deaths.end(),
                   [](const replay::Death& a, const replay::Death& b) { return a.tick < b.tick; });
  m.summary.ticks = static_cast<int>(frames) - 1;
  return out;
}

}  // namespace micro3d::render
