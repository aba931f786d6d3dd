#pragma once
// A replay seen at any moment of game time: positions and headings
// interpolated between ticks (ticks are 10 Hz, video is 30 fps or more),
// trails of the last seconds, tracers of recent shots, deaths, and the HUD's
// running totals.
#include <string>
#include <vector>

#include "render/hud.hpp"
#include "render/scene.hpp"
#include "render/style.hpp"
#include "replays/behaviour.hpp"
#include "replays/replay.hpp"

namespace micro3d::render {

// "member 83 (most survival, knee)": a front member as the HUD and the reel's
// captions name it, its role in words (replays/member_role.hpp).
std::string member_title(const replay::MemberInfo& member);

// The second replay's units in a ghost comparison (ghost_overlay.hpp):
// drawn at `alpha` and left out of the HUD, which tells the first replay
// (`host`: its sides, counts and behaviour) and names them by `title`.
struct GhostUnits {
  const replay::Replay* host = nullptr;  // none: no ghosts
  int first = 0, count = 0;              // their units in the replay played
  double alpha = 1;
  std::string title;
  bool has(int unit) const { return host && unit >= first && unit < first + count; }
};

class Playback {
 public:
  Playback(const replay::Replay& replay, const RenderStyle& style, GhostUnits ghosts = {});

  double duration() const;  // game seconds from the first to the last tick
  const replay::Replay& replay() const { return replay_; }
  // How each of the replay's unit types is drawn (its mesh and size).
  const std::vector<UnitTypeLook>& looks() const { return looks_; }
  WorldBox world() const;

  // The scene at game time `t` (clamped to [0, duration()]); `out` is reused.
  void scene_at(double t, SceneFrame& out) const;
  HudState hud_at(double t) const;
  // Positions of the units alive at `t` (for camera framing).
  void living_positions(double t, std::vector<Eigen::Vector3d>& out) const;
  Eigen::Vector3d position_at(int unit, double t) const;
  // Its heading at `t`, a unit vector (+x when the replay's is zero).
  Eigen::Vector3d heading_at(int unit, double t) const;
  // Whether `unit` is alive at `t` (shown until game time d dt when it dies
  // in tick d), and that tick (-1: it survived).
  bool alive(int unit, double t) const;
  int death_tick(int unit) const { return death_tick_[unit]; }

 private:
  // (frame index k, fraction a) of game time t: state = frames[k] + a (frames[k+1] - frames[k]).
  void locate(double t, int& k, double& a) const;
  Eigen::Vector3d position(int unit, int k, double a) const;
  Eigen::Vector3d heading(int unit, int k, double a) const;
  bool alive_at(int unit, int k, double a, double* since_death) const;

  const replay::Replay& replay_;
  RenderStyle style_;
  replay::Behaviour behaviour_;  // the host's, with ghosts
  GhostUnits ghosts_;
  std::vector<UnitTypeLook> looks_;                    // per unit type of the replay
  std::vector<int> death_tick_;                        // per unit; -1: survived
  std::vector<std::array<double, 2>> damage_by_tick_;  // cumulative damage dealt by side
};

}  // namespace micro3d::render
