#include "render/director.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace micro3d::render {
namespace {

constexpr double kDegrees = std::numbers::pi / 180;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Scores units from the replay's events (step 1 of the design note).
class Scorer {
 public:
  Scorer(const DirectorStyle& style, const Playback& playback)
      : style_(style), playback_(playback), replay_(playback.replay()) {
    const int n = static_cast<int>(replay_.meta.units.size());
    fired_.resize(n);
    hit_.resize(n);
    for (const replay::Shot& s : replay_.shots) {
      fired_[s.shooter].push_back(s.tick);
      if (s.damage > 0) hit_[s.target].push_back(s.tick);
    }
  }

  std::vector<ScoredUnit> framed(double t) const {
    const auto& meta = replay_.meta;
    const int n = static_cast<int>(meta.units.size());
    const double dt = meta.dt;
    std::vector<ScoredUnit> all;
    for (int i = 0; i < n; ++i) {
      ScoredUnit u;
      u.unit = i;
      u.side = meta.units[i].side & 1;
      if (playback_.alive(i, t)) {
        u.position = playback_.position_at(i, t);
      } else {
        const double died = playback_.death_tick(i) * dt;
        if (t - died >= style_.event_seconds) continue;
        u.living = false;
        u.position = playback_.position_at(i, died);
      }
      all.push_back(u);
    }
    for (ScoredUnit& u : all) {
      if (!u.living) {
        u.interest = style_.death_weight;
        continue;
      }
      const double range = meta.types[meta.units[u.unit].type].weapon_range;
      bool engaged = false;
      for (const ScoredUnit& e : all) {
        if (!e.living || e.side == u.side) continue;
        const double reach =
            style_.reach_factor * std::max(range, meta.types[meta.units[e.unit].type].weapon_range);
        if ((e.position - u.position).squaredNorm() <= reach * reach) {
          engaged = true;
          break;
        }
      }
      u.interest = (u.side == 0 ? style_.player_weight : style_.opponent_weight) *
                   (engaged ? style_.combat_multiplier : 1.0);
      u.interest += style_.shot_weight * recent(fired_[u.unit], t) +
                    style_.hit_weight * recent(hit_[u.unit], t);
    }
    std::vector<ScoredUnit> out;
    for (const ScoredUnit& u : all)
      if (u.interest >= style_.frame_threshold) out.push_back(u);
    if (out.empty())
      for (const ScoredUnit& u : all)
        if (u.living) out.push_back(u);
    return out;
  }

 private:
  // Events of `ticks` (sorted) in the last event_seconds up to t.
  int recent(const std::vector<int>& ticks, double t) const {
    const double dt = replay_.meta.dt;
    const auto lo = std::lower_bound(ticks.begin(), ticks.end(), (t - style_.event_seconds) / dt,
                                     [](int tick, double v) { return tick <= v; });
    const auto hi = std::upper_bound(ticks.begin(), ticks.end(), t / dt + 1e-9,
                                     [](double v, int tick) { return v < tick; });
    return hi > lo ? static_cast<int>(hi - lo) : 0;
  }

  const DirectorStyle& style_;
  const Playback& playback_;
  const replay::Replay& replay_;
  std::vector<std::vector<int>> fired_, hit_;  // per unit, ticks of shots fired and hits taken
};

// The camera's axes for a view direction: d from the target to the eye,
// r and u the screen's right and up (as view_matrix makes them).
struct Basis {
  Eigen::Vector3d d, r, u;
};

Basis basis(double elevation, double azimuth) {
  Basis b;
  b.d = {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
         std::sin(elevation)};
  const Eigen::Vector3d forward = -b.d;
  b.r = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  b.u = b.r.cross(forward);
  return b;
}

// What fits a viewport. A view is placed by its subject point g and its
// distance D: the camera looks along -d from g + D d, turned up or down so
// that g shows at the height of the window's middle (the viewport less the
// clearances kept for the HUD and the inset): it aims at g - middle D u. A
// point p, with q = p - g and a = q.d, is then inside when
//   |q.r| <= kx (D - a)   and   |q.u + middle a| <= half (D - a),
// lengths in tan units (offset / depth), the window shrunk to `fill`.
struct Lens {
  double kx = 1, half = 1, middle = 0, min_distance = 1;
};

Lens lens_of(const DirectorStyle& d, double fov_degrees, double aspect) {
  const double t = std::tan(fov_degrees * kDegrees / 2);
  // The window in normalised device coordinates (y up).
  const double top = 1 - 2 * d.top_clearance, bottom = -1 + 2 * d.bottom_clearance;
  Lens l;
  l.kx = d.fill * aspect * t;
  l.half = d.fill * (top - bottom) / 2 * t;
  l.middle = (top + bottom) / 2 * t;
  l.min_distance = d.min_view_height / 2 / t;
  return l;
}

// The least distance at which every point is inside the view of subject g.
double required(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& g,
                const Basis& b, const Lens& lens) {
  double distance = lens.min_distance;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = p - g;
    const double a = q.dot(b.d);
    distance = std::max({distance, std::fabs(q.dot(b.r)) / lens.kx + a,
                         std::fabs(q.dot(b.u) + lens.middle * a) / lens.half + a});
  }
  return distance;
}

struct Fit {
  Eigen::Vector3d subject = Eigen::Vector3d::Zero();  // g
  double distance = 0;
};

// The ideal view of `points`: the subject in the middle of their extent
// across the screen, along the view and (depth-corrected) up the window,
// as close as they allow.
Fit fit(const std::vector<Eigen::Vector3d>& points, const Basis& b, const Lens& lens) {
  double lo_r = kInfinity, hi_r = -kInfinity, lo_d = kInfinity, hi_d = -kInfinity;
  for (const Eigen::Vector3d& p : points) {
    lo_r = std::min(lo_r, p.dot(b.r)), hi_r = std::max(hi_r, p.dot(b.r));
    lo_d = std::min(lo_d, p.dot(b.d)), hi_d = std::max(hi_d, p.dot(b.d));
  }
  const double gd = (lo_d + hi_d) / 2;
  double lo_u = kInfinity, hi_u = -kInfinity;
  for (const Eigen::Vector3d& p : points) {
    const double w = p.dot(b.u) + lens.middle * (p.dot(b.d) - gd);
    lo_u = std::min(lo_u, w), hi_u = std::max(hi_u, w);
  }
  Fit f;
  f.subject = (lo_r + hi_r) / 2 * b.r + (lo_u + hi_u) / 2 * b.u + gd * b.d;
  f.distance = required(points, f.subject, b, lens);
  return f;
}

// The camera of a view of subject g at `distance`.
Camera camera_for(const Eigen::Vector3d& g, double distance, const Basis& b, const Lens& lens,
                  double fov_degrees) {
  Camera c;
  c.fov_y_degrees = fov_degrees;
  c.target = g - lens.middle * distance * b.u;
  c.eye = c.target + distance * b.d;
  c.near_plane = std::max(1.0, 0.02 * distance);
  c.far_plane = 60 * distance + 20000;
  return c;
}

// A frame's framed units and, when the player side's living units are two
// or more, their split into two groups: the longest edge of the minimum
// spanning tree (Prim's) cuts it; every other framed unit joins the group of
// its nearest living player unit.
struct FrameUnits {
  std::vector<ScoredUnit> units;
  std::vector<std::uint8_t> group;  // per unit of `units`, 0 or 1
  bool splittable = false;
};

FrameUnits split_units(std::vector<ScoredUnit> units) {
  FrameUnits f;
  f.units = std::move(units);
  f.group.assign(f.units.size(), 0);
  std::vector<int> players;
  for (int k = 0; k < static_cast<int>(f.units.size()); ++k)
    if (f.units[k].side == 0 && f.units[k].living) players.push_back(k);
  const int n = static_cast<int>(players.size());
  if (n < 2) return f;
  auto dist = [&](int a, int b) {
    return (f.units[players[a]].position - f.units[players[b]].position).norm();
  };
  std::vector<double> best(n, kInfinity);
  std::vector<int> parent(n, -1);
  std::vector<bool> in(n, false);
  best[0] = 0;
  int cut = -1;  // the tree's longest edge: (cut, parent[cut])
  for (int step = 0; step < n; ++step) {
    int v = -1;
    for (int k = 0; k < n; ++k)
      if (!in[k] && (v < 0 || best[k] < best[v])) v = k;
    in[v] = true;
    if (parent[v] >= 0 && (cut < 0 || best[v] > best[cut])) cut = v;
    for (int k = 0; k < n; ++k)
      if (!in[k] && dist(v, k) < best[k]) best[k] = dist(v, k), parent[k] = v;
  }
  // The cut side: cut and its descendants in the tree.
  std::vector<std::uint8_t> side(n, 0);
  for (int k = 0; k < n; ++k) {
    int a = k;
    while (a >= 0 && a != cut) a = parent[a];
    side[k] = a == cut ? 1 : 0;
  }
  for (int k = 0; k < static_cast<int>(f.units.size()); ++k) {
    int nearest = 0;
    double d = kInfinity;
    for (int p = 0; p < n; ++p) {
      const double e = (f.units[players[p]].position - f.units[k].position).squaredNorm();
      if (e < d) d = e, nearest = p;
    }
    f.group[k] = side[nearest];
  }
  f.splittable = true;
  return f;
}

std::vector<Eigen::Vector3d> positions(const FrameUnits& f, int group) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t k = 0; k < f.units.size(); ++k)
    if (group < 0 || f.group[k] == group) out.push_back(f.units[k].position);
  return out;
}

// A candidate shot: a layout (1 or 2 views) and an azimuth.
struct Candidate {
  int views = 1;
  double azimuth = 0;  // radians
};

double wrap(double angle) {
  return std::remainder(angle, 2 * std::numbers::pi);  // to [-pi, pi]
}

class Director {
 public:
  Director(const CameraStyle& style, const Playback& playback, int fps,
           const std::vector<double>& times, double aspect)
      : style_(style),
        d_(style.director),
        playback_(playback),
        fps_(fps),
        frames_(static_cast<int>(times.size())),
        times_(times) {
    elevation_ = style.elevation_degrees * kDegrees;
    lens_[0] = lens_of(d_, style.fov_degrees, aspect);
    lens_[1] = lens_of(d_, style.fov_degrees, aspect / 2);
    // A comparison's tiles are small and side by side already: no split.
    for (int views = 1; views <= (d_.split ? 2 : 1); ++views)
      for (int k = 0; k < d_.azimuths; ++k)
        candidates_.push_back(
            {views, style.azimuth_degrees * kDegrees + 2 * std::numbers::pi * k / d_.azimuths});
    const Scorer scorer(d_, playback);
    units_.resize(frames_);
    for (int j = 0; j < frames_; ++j) units_[j] = split_units(scorer.framed(times_[j]));
    find_events();
    cost_prefix();
  }

  Direction run() {
    choose_shots();
    Direction out;
    out.shots = shots_;
    film(out.framings);
    return out;
  }

 private:
  // Deaths and the skirmish's first shot, as the video frames they fall in.
  void find_events() {
    event_.assign(frames_, false);
    const auto& r = playback_.replay();
    std::vector<double> at;
    for (const replay::Death& d : r.deaths) at.push_back(d.tick * r.meta.dt);
    if (!r.shots.empty()) at.push_back(r.shots.front().tick * r.meta.dt);
    for (double t : at) {
      const auto it = std::lower_bound(times_.begin(), times_.end(), t - 1e-9);
      if (it != times_.end()) event_[it - times_.begin()] = true;
    }
  }

  // Candidate c's cost at frame j: the framed units' interest-weighted
  // camera distance (a split's times split_penalty; infinite when a group
  // would be empty).
  double cost(const Candidate& c, int j) const {
    const FrameUnits& f = units_[j];
    if (f.units.empty()) return 0;
    const Basis b = basis(elevation_, c.azimuth);
    if (c.views == 1) return fit(positions(f, -1), b, lens_[0]).distance;
    if (!f.splittable) return kInfinity;
    std::array<double, 2> distance{};
    for (int g = 0; g < 2; ++g) distance[g] = fit(positions(f, g), b, lens_[1]).distance;
    double weighted = 0, total = 0;
    for (std::size_t k = 0; k < f.units.size(); ++k)
      weighted += f.units[k].interest * distance[f.group[k]], total += f.units[k].interest;
    return d_.split_penalty * (total > 0 ? weighted / total : std::max(distance[0], distance[1]));
  }

  void cost_prefix() {
    prefix_.assign(candidates_.size(), std::vector<double>(frames_ + 1, 0));
    for (std::size_t c = 0; c < candidates_.size(); ++c)
      for (int j = 0; j < frames_; ++j) {
        const double v = cost(candidates_[c], j);
        // An impossible frame makes the whole window impossible.
        prefix_[c][j + 1] = prefix_[c][j] + (std::isfinite(v) ? v : 1e300);
      }
  }

  int min_frames() const {
    return std::max(1, static_cast<int>(std::lround(d_.min_shot_seconds * fps_)));
  }
  int max_frames() const {
    return std::max(min_frames(), static_cast<int>(std::lround(d_.max_shot_seconds * fps_)));
  }

  // Mean cost of candidate c over the min_shot_seconds from frame j.
  double window(int c, int j) const {
    const int end = std::min(frames_, j + min_frames());
    return (prefix_[c][end] - prefix_[c][j]) / std::max(1, end - j);
  }

  // The cheapest candidate from frame j (the first of equals), other than
  // `except`.
  int best(int j, int except) const {
    int b = -1;
    for (int c = 0; c < static_cast<int>(candidates_.size()); ++c)
      if (c != except && (b < 0 || window(c, j) < window(b, j))) b = c;
    return b;
  }

  void choose_shots() {
    if (frames_ <= 0) return;
    int current = best(0, -1);
    int start = 0;
    bool event = false;
    auto close = [&](int last) {
      shots_.push_back({start, last, candidates_[current].views,
                        std::remainder(candidates_[current].azimuth / kDegrees, 360.0)});
      shot_candidate_.push_back(current);
    };
    for (int j = 1; j < frames_; ++j) {
      event = event || event_[j];
      const int age = j - start;
      // No shot starts within the minimum of the clip's end, so the last
      // one is as long as the others.
      if (age < min_frames() || frames_ - j < min_frames()) continue;
      int next = -1;
      if (age >= max_frames()) {
        next = best(j, current);
      } else {
        const int b = best(j, -1);
        const double gain = event ? d_.event_gain : d_.reframe_gain;
        if (b != current && window(b, j) < gain * window(current, j)) next = b;
      }
      if (next < 0 || window(next, j) >= 1e299) continue;
      close(j - 1);
      current = next, start = j, event = false;
    }
    close(frames_ - 1);
  }

  // Per view of the current shot: the smoothed subject point and distance.
  struct ViewState {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double distance = 1;
    Fit last;  // the ideal it followed at the last frame
    bool set = false;
  };

  Camera camera_of(const ViewState& v, const Basis& b, const Lens& lens) const {
    return camera_for(v.centre, v.distance, b, lens, style_.fov_degrees);
  }

  // The groups of frame j in view order: at a shot's first frame the one
  // further left on screen first; after, each view keeps the group sharing
  // most units with its last frame's (a group's index may swap as units move).
  std::array<int, 2> view_order(int j, const Basis& b, bool first,
                                const std::vector<std::uint8_t>& last_view) const {
    const FrameUnits& f = units_[j];
    if (first) {
      std::array<double, 2> x{0, 0};
      std::array<int, 2> n{0, 0};
      for (std::size_t k = 0; k < f.units.size(); ++k)
        x[f.group[k]] += f.units[k].position.dot(b.r), n[f.group[k]] += 1;
      const bool swap = n[0] > 0 && n[1] > 0 && x[1] / n[1] < x[0] / n[0];
      return swap ? std::array<int, 2>{1, 0} : std::array<int, 2>{0, 1};
    }
    int same = 0, crossed = 0;
    for (std::size_t k = 0; k < f.units.size(); ++k) {
      const int was = last_view[f.units[k].unit];
      if (was == 255) continue;
      (was == f.group[k] ? same : crossed) += 1;
    }
    return crossed > same ? std::array<int, 2>{1, 0} : std::array<int, 2>{0, 1};
  }

  void film(std::vector<Framing>& out) {
    // Exponential smoothing, dx/dt = (ideal - x) / pan_seconds, solved
    // exactly over each frame with the ideal moving linearly from the last
    // frame's to this one's: a target moving steadily is followed with the
    // same lag (pan_seconds of its motion) at any fps, not one that shrinks
    // by half a frame as plain x += (1 - k)(ideal - x) does.
    const double keep = std::exp(-1.0 / (fps_ * d_.pan_seconds));
    const double alpha = 1 - keep, ramp = d_.pan_seconds * fps_ * (1 - keep);
    auto follow = [&](auto& x, const auto& last, const auto& ideal) {
      x = ideal + (x - last) * keep - (ideal - last) * ramp;
    };
    const int n = static_cast<int>(playback_.replay().meta.units.size());
    out.resize(frames_);
    std::array<ViewState, 2> state;
    double azimuth = 0;
    std::vector<std::uint8_t> last_view(n, 255);
    Framing previous;
    for (std::size_t s = 0; s < shots_.size(); ++s) {
      const Candidate& c = candidates_[shot_candidate_[s]];
      const int views = c.views;
      for (int j = shots_[s].first; j <= shots_[s].last; ++j) {
        const bool first = j == shots_[s].first;
        const FrameUnits& f = units_[j];
        Framing& fr = out[j];
        fr.shot = static_cast<int>(s) + 1;
        fr.view_count = views;
        if (first) {
          // Cut or pan into the new shot.
          bool cut = s == 0 || views != shots_[s - 1].views ||
                     std::fabs(wrap(c.azimuth - azimuth)) > d_.cut_degrees * kDegrees;
          const Basis nb = basis(elevation_, c.azimuth);
          const std::array<int, 2> order = view_order(j, nb, true, last_view);
          for (int v = 0; v < views && !cut; ++v) {
            const auto pts = positions(f, views == 1 ? -1 : order[v]);
            if (pts.empty() || !state[v].set) continue;
            const Fit ideal = fit(pts, nb, lens_[views - 1]);
            const double height =
                2 * state[v].distance * std::tan(style_.fov_degrees * kDegrees / 2);
            cut = (ideal.subject - state[v].centre).norm() > d_.cut_distance * height;
          }
          if (cut) {
            azimuth = c.azimuth;
            for (ViewState& v : state) v.set = false;
            std::fill(last_view.begin(), last_view.end(), 255);
          }
        }
        azimuth += (j == 0 ? 1.0 : alpha) * wrap(c.azimuth - azimuth);
        const Basis b = basis(elevation_, azimuth);
        const std::array<int, 2> order = views == 1
                                             ? std::array<int, 2>{-1, -1}
                                             : view_order(j, b, first && !state[0].set, last_view);
        for (int v = 0; v < views; ++v) {
          View& view = fr.views[v];
          view.x0 = views == 1 ? 0.0 : 0.5 * v;
          view.x1 = views == 1 ? 1.0 : 0.5 * (v + 1);
          const auto pts = positions(f, order[v]);
          if (pts.empty()) {
            // Nothing to frame here (its units died): hold the last camera.
            view.camera =
                j > 0 && previous.view_count > v ? previous.views[v].camera : fallback_camera(b);
            continue;
          }
          const Lens& lens = lens_[views - 1];
          const Fit ideal = fit(pts, b, lens);
          ViewState& st = state[v];
          if (!st.set) {
            st.centre = ideal.subject, st.distance = ideal.distance, st.set = true;
          } else {
            follow(st.centre, st.last.subject, ideal.subject);
            follow(st.distance, st.last.distance, ideal.distance);
          }
          st.last = ideal;
          st.distance = std::max(st.distance, required(pts, st.centre, b, lens));
          view.camera = camera_of(st, b, lens);
        }
        if (views == 2) {
          // Every living unit in the view of its group (the unframed ones
          // with their nearest framed unit's).
          fr.unit_view.assign(n, 0);
          for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d p = playback_.position_at(i, times_[j]);
            double d = kInfinity;
            for (std::size_t k = 0; k < f.units.size(); ++k) {
              const double e = (f.units[k].position - p).squaredNorm();
              if (e < d) d = e, fr.unit_view[i] = order[1] == f.group[k] ? 1 : 0;
            }
          }
          last_view = fr.unit_view;
        } else {
          std::fill(last_view.begin(), last_view.end(), 0);
        }
        previous = fr;
      }
    }
  }

  // Nothing framed from the start: the world's centre from afar.
  Camera fallback_camera(const Basis& b) const {
    const WorldBox w = playback_.world();
    ViewState v;
    v.centre = (w.min + w.max) / 2;
    v.distance = std::max(lens_[0].min_distance, (w.max - w.min).norm());
    return camera_of(v, b, lens_[0]);
  }

  const CameraStyle& style_;
  const DirectorStyle& d_;
  const Playback& playback_;
  int fps_, frames_;
  double elevation_ = 0;
  std::array<Lens, 2> lens_;  // one view, a half of a split
  std::vector<Candidate> candidates_;
  std::vector<double> times_;
  std::vector<FrameUnits> units_;
  std::vector<bool> event_;
  std::vector<std::vector<double>> prefix_;  // per candidate, prefix sums of its cost
  std::vector<ShotSpan> shots_;
  std::vector<int> shot_candidate_;
};

}  // namespace

Camera overview_camera(const Playback& playback, InsetMode mode, double fov_degrees,
                       double aspect) {
  // Everything the skirmish covers, sampled as the fixed cameras sample it.
  std::vector<Eigen::Vector3d> points, all;
  const double step = std::max(playback.replay().meta.dt, playback.duration() / 200);
  for (double t = 0; t <= playback.duration() + 1e-9; t += step) {
    playback.living_positions(t, points);
    all.insert(all.end(), points.begin(), points.end());
  }
  if (all.empty()) all.push_back((playback.world().min + playback.world().max) / 2);
  DirectorStyle whole;
  whole.fill = 0.9;
  whole.top_clearance = whole.bottom_clearance = 0;
  whole.min_view_height = 200;
  const Lens lens = lens_of(whole, fov_degrees, aspect);
  // Nearly straight down (85 degrees keeps the screen's up the camera's own,
  // as view_matrix makes it) or from the side; whichever way round puts the
  // skirmish's long axis across the inset.
  const double elevation = (mode == InsetMode::kSide ? 3 : 85) * kDegrees;
  Camera best;
  double best_distance = kInfinity;
  for (const double azimuth : {-90 * kDegrees, 0.0}) {
    const Basis b = basis(elevation, azimuth);
    const Fit f = fit(all, b, lens);
    if (f.distance >= best_distance) continue;
    best_distance = f.distance;
    best = camera_for(f.subject, f.distance, b, lens, fov_degrees);
  }
  return best;
}

std::vector<ScoredUnit> framed_units(const DirectorStyle& style, const Playback& playback,
                                     double t) {
  return Scorer(style, playback).framed(t);
}

Direction direct(const CameraStyle& style, const Playback& playback, int fps,
                 const std::vector<double>& times, double aspect) {
  return Director(style, playback, fps, times, aspect).run();
}

}  // namespace micro3d::render
