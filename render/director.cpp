#include "render/director.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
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
      u.radius = playback_.looks()[meta.units[i].type].size / 2;
      if (playback_.alive(i, t)) {
        u.position = playback_.position_at(i, t);
        u.heading = playback_.heading_at(i, t);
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

// What fits a view. A view is placed by its subject point g and its
// distance D: the camera looks along -d from g + D d, turned up or down so
// that g shows at the window's middle, a height `middle` (lengths on screen
// in tan units: offset / depth, y up from the view's centre): it aims at
// g - middle D u. A point p, with q = p - g and a = q.d, then shows at
//   (0, middle) + (q.r, q.u + middle a) / (D - a):
// on a ray from the window's middle, further out the closer the camera.
// The window is the view (its footer band off) less the rectangles the HUD's
// panel and the inset cover, and every ray from the middle leaves it once:
// the point is inside while 1 / (D - a) is at most `fill` of where its ray
// leaves (the window shrunk to `fill` round its middle, the covered corners
// grown the same way), whatever else the camera frames.
struct Box {
  double x0, y0, x1, y1;  // tan units, y up
};

struct Lens {
  double half_width = 1, top = 1, bottom = -1;  // the view's edges less the footer
  double middle = 0;
  double fill = 0.8;
  double min_distance = 1;
  std::vector<Box> covered;
};

// The lens of the view spanning x0..x1 of a tile of width/height `aspect`
// (y from the top), with the tile's covered parts.
Lens lens_of(const DirectorStyle& d, double fov_degrees, double aspect, double x0 = 0,
             double x1 = 1) {
  const double t = std::tan(fov_degrees * kDegrees / 2);
  Lens l;
  l.half_width = aspect * (x1 - x0) * t;
  l.bottom = (-1 + 2 * d.bottom_clearance) * t;
  l.top = t;
  l.fill = d.fill;
  l.min_distance = d.min_view_height / 2 / t;
  // The middle: halfway up the free height at the view's centre line.
  double free_top = t;
  for (const CoverRect& c : d.covered) {
    if (c.x1 <= x0 || c.x0 >= x1) continue;
    auto x = [&](double f) { return ((f - x0) / (x1 - x0) * 2 - 1) * l.half_width; };
    const Box b{x(std::max(c.x0, x0)), (1 - 2 * c.y1) * t, x(std::min(c.x1, x1)),
                (1 - 2 * c.y0) * t};
    if (b.x0 <= 0 && b.x1 >= 0 && b.y0 > l.bottom) free_top = std::min(free_top, b.y0);
    l.covered.push_back(b);
  }
  l.middle = (free_top + l.bottom) / 2;
  return l;
}

// How far along its ray (screen offset from the window's middle per unit of
// `v`) a point leaves the window.
double ray_exit(const Eigen::Vector2d& v, const Lens& lens) {
  double s = kInfinity;
  if (v.x() != 0) s = lens.half_width / std::fabs(v.x());
  if (v.y() > 0) s = std::min(s, (lens.top - lens.middle) / v.y());
  if (v.y() < 0) s = std::min(s, (lens.bottom - lens.middle) / v.y());
  for (const Box& b : lens.covered) {
    // The ray (0, middle) + s v against the box, slab by slab.
    double in = -kInfinity, out = kInfinity;
    const double lo[2] = {b.x0, b.y0 - lens.middle}, hi[2] = {b.x1, b.y1 - lens.middle};
    for (int k = 0; k < 2; ++k) {
      if (v[k] == 0) {
        if (lo[k] > 0 || hi[k] < 0) in = kInfinity;
        continue;
      }
      const double a = lo[k] / v[k], c = hi[k] / v[k];
      in = std::max(in, std::min(a, c)), out = std::min(out, std::max(a, c));
    }
    if (in <= out && in > 0) s = std::min(s, in);  // (in <= 0: the middle is covered; no box)
  }
  return s;
}

// What a view frames: a unit's centre (x, y, z) and half its drawn length
// (w; 0 for a point), so that the whole unit, not its centre, is kept in.
using Extent = Eigen::Vector4d;

// The points that stand for a unit seen along basis b, each with the share
// of the window it may reach: its centre within `fill` (the composition's
// margin), and the whole unit within the window itself, so that none is cut
// by the window's edge. The unit lies in the cube of half-side `radius`
// (half its drawn length) round its centre, and the face of that cube
// nearest the camera bounds its picture (a point further away shows nearer
// the window's middle): its four corners stand for the unit.
template <typename F>
void for_each_point(const Extent& e, const Basis& b, double fill, F&& f) {
  const Eigen::Vector3d p = e.head<3>();
  f(p, fill);
  const double r = e.w();
  if (r <= 0) return;
  const Eigen::Vector3d near = p + r * b.d;
  for (const double x : {-r, r})
    for (const double y : {-r, r}) f(Eigen::Vector3d(near + x * b.r + y * b.u), 1.0);
}

// The least distance at which every unit is inside the view of subject g.
double required(const std::vector<Extent>& units, const Eigen::Vector3d& g, const Basis& b,
                const Lens& lens) {
  double distance = lens.min_distance;
  for (const Extent& e : units)
    for_each_point(e, b, lens.fill, [&](const Eigen::Vector3d& p, double fill) {
      const Eigen::Vector3d q = p - g;
      const double a = q.dot(b.d);
      const Eigen::Vector2d v(q.dot(b.r), q.dot(b.u) + lens.middle * a);
      const double s = ray_exit(v, lens);
      distance = std::max(distance, std::isfinite(s) ? a + 1 / (fill * s) : a);
    });
  return distance;
}

struct Fit {
  Eigen::Vector3d subject = Eigen::Vector3d::Zero();  // g
  double distance = 0;
};

// The ideal view of `units`: the subject in the middle of their extent
// across the screen, along the view and (depth-corrected) up the window,
// as close as they allow.
Fit fit(const std::vector<Extent>& units, const Basis& b, const Lens& lens) {
  double lo_r = kInfinity, hi_r = -kInfinity, lo_d = kInfinity, hi_d = -kInfinity;
  for (const Extent& e : units) {
    const Eigen::Vector3d p = e.head<3>();
    lo_r = std::min(lo_r, p.dot(b.r)), hi_r = std::max(hi_r, p.dot(b.r));
    lo_d = std::min(lo_d, p.dot(b.d)), hi_d = std::max(hi_d, p.dot(b.d));
  }
  const double gd = (lo_d + hi_d) / 2;
  double lo_u = kInfinity, hi_u = -kInfinity;
  for (const Extent& e : units) {
    const Eigen::Vector3d p = e.head<3>();
    const double w = p.dot(b.u) + lens.middle * (p.dot(b.d) - gd);
    lo_u = std::min(lo_u, w), hi_u = std::max(hi_u, w);
  }
  Fit f;
  f.subject = (lo_r + hi_r) / 2 * b.r + (lo_u + hi_u) / 2 * b.u + gd * b.d;
  f.distance = required(units, f.subject, b, lens);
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

// A frame's framed units and their splits into 2 to kMaxViews groups: with
// k groups, the k - 1 longest edges of the player side's living units'
// minimum spanning tree (Prim's) cut it; every other framed unit joins the
// group of its nearest living player unit.
struct FrameUnits {
  std::vector<ScoredUnit> units;
  // groups[k - 1]: per unit of `units`, its group (0 .. k-1) of a split into
  // k; empty when fewer than k player units live (groups[0]: all in 0).
  std::array<std::vector<std::uint8_t>, kMaxViews> groups;
  bool splits(int k) const { return !groups[k - 1].empty(); }
  // The groups of the split into `views`, or of the largest there is (the
  // further views' groups are then empty: a unit died within a shot).
  const std::vector<std::uint8_t>& split(int views) const {
    while (views > 1 && !splits(views)) --views;
    return groups[views - 1];
  }
};

FrameUnits split_units(std::vector<ScoredUnit> units, int max_views) {
  FrameUnits f;
  f.units = std::move(units);
  f.groups[0].assign(f.units.size(), 0);
  std::vector<int> players;
  for (int k = 0; k < static_cast<int>(f.units.size()); ++k)
    if (f.units[k].side == 0 && f.units[k].living) players.push_back(k);
  const int n = static_cast<int>(players.size());
  if (n < 2 || max_views < 2) return f;
  auto dist = [&](int a, int b) {
    return (f.units[players[a]].position - f.units[players[b]].position).norm();
  };
  std::vector<double> best(n, kInfinity);
  std::vector<int> parent(n, -1);
  std::vector<bool> in(n, false);
  best[0] = 0;
  std::vector<int> edges;  // tree edges (v, parent[v]) by v, longest first below
  for (int step = 0; step < n; ++step) {
    int v = -1;
    for (int k = 0; k < n; ++k)
      if (!in[k] && (v < 0 || best[k] < best[v])) v = k;
    in[v] = true;
    if (parent[v] >= 0) edges.push_back(v);
    for (int k = 0; k < n; ++k)
      if (!in[k] && dist(v, k) < best[k]) best[k] = dist(v, k), parent[k] = v;
  }
  // Longest first; equal lengths in the order Prim's added them.
  std::stable_sort(edges.begin(), edges.end(), [&](int a, int b) { return best[a] > best[b]; });
  // Nearest living player unit of every framed unit.
  std::vector<int> nearest(f.units.size(), 0);
  for (std::size_t k = 0; k < f.units.size(); ++k) {
    double d = kInfinity;
    for (int p = 0; p < n; ++p) {
      const double e = (f.units[players[p]].position - f.units[k].position).squaredNorm();
      if (e < d) d = e, nearest[k] = p;
    }
  }
  for (int k = 2; k <= std::min(max_views, n); ++k) {
    // Cutting the k - 1 longest edges leaves k trees; a player unit's group
    // is its tree's, numbered by the tree's first unit.
    std::vector<bool> cut(n, false);
    for (int e = 0; e < k - 1; ++e) cut[edges[e]] = true;
    std::vector<int> root(n);
    for (int v = 0; v < n; ++v) {
      int a = v;
      while (!cut[a] && parent[a] >= 0) a = parent[a];
      root[v] = a;
    }
    std::vector<int> label(n, -1);
    int labels = 0;
    for (int v = 0; v < n; ++v)
      if (label[root[v]] < 0) label[root[v]] = labels++;
    std::vector<std::uint8_t>& g = f.groups[k - 1];
    g.resize(f.units.size());
    for (std::size_t u = 0; u < f.units.size(); ++u)
      g[u] = static_cast<std::uint8_t>(label[root[nearest[u]]]);
  }
  return f;
}

// The units of group `group` of the split into `views` (-1: every unit).
std::vector<Extent> extents(const FrameUnits& f, int views, int group) {
  std::vector<Extent> out;
  const std::vector<std::uint8_t>& g = f.split(views);
  for (std::size_t k = 0; k < f.units.size(); ++k)
    if (group < 0 || g[k] == group) {
      const ScoredUnit& u = f.units[k];
      out.emplace_back(u.position.x(), u.position.y(), u.position.z(), u.radius);
    }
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
    for (int views = 1; views <= kMaxViews; ++views)
      for (int v = 0; v < views; ++v)
        lens_[views - 1][v] = lens_of(d_, style.fov_degrees, aspect, static_cast<double>(v) / views,
                                      static_cast<double>(v + 1) / views);
    // A comparison's tiles are small and side by side already: no split.
    for (int views = 1; views <= d_.max_views; ++views)
      for (int k = 0; k < d_.azimuths; ++k)
        candidates_.push_back(
            {views, style.azimuth_degrees * kDegrees + 2 * std::numbers::pi * k / d_.azimuths});
    const Scorer scorer(d_, playback);
    units_.resize(frames_);
    for (int j = 0; j < frames_; ++j)
      units_[j] = split_units(scorer.framed(times_[j]), d_.max_views);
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

  // How much of the player units' length direction b shows: the mean over
  // them of the sine of the angle between heading and line of sight (1 seen
  // broadside, 0 nose on), at least foreshortening_floor. When the floor
  // (min_view_height) holds every direction at the same distance, this is
  // what tells them apart: vultures seen from the side, not end on.
  double seen(const FrameUnits& f, const Basis& b) const {
    double sum = 0;
    int n = 0;
    for (const ScoredUnit& u : f.units)
      if (u.living && u.side == 0) {
        const double along = u.heading.dot(b.d);
        sum += std::sqrt(std::max(0.0, 1 - along * along)), ++n;
      }
    return std::max(d_.foreshortening_floor, n > 0 ? sum / n : 1.0);
  }

  // Candidate c's cost at frame j: the framed units' interest-weighted
  // camera distance (a split's times split_penalty per view past the first;
  // infinite when there are fewer player units than views), over how much
  // of the player units' length the direction shows (seen): about the
  // inverse of how long they are drawn.
  double cost(const Candidate& c, int j) const {
    const FrameUnits& f = units_[j];
    if (f.units.empty()) return 0;
    const Basis b = basis(elevation_, c.azimuth);
    if (c.views == 1) return fit(extents(f, 1, -1), b, lens_[0][0]).distance / seen(f, b);
    if (!f.splits(c.views)) return kInfinity;
    // Each group in the view it would start in, left to right on screen.
    const Order order = view_order(j, c.views, b, true, {});
    std::array<double, kMaxViews> distance{};
    for (int v = 0; v < c.views; ++v)
      distance[order[v]] = fit(extents(f, c.views, order[v]), b, lens_[c.views - 1][v]).distance;
    const std::vector<std::uint8_t>& group = f.groups[c.views - 1];
    double weighted = 0, total = 0;
    for (std::size_t k = 0; k < f.units.size(); ++k)
      weighted += f.units[k].interest * distance[group[k]], total += f.units[k].interest;
    const double mean =
        total > 0 ? weighted / total : *std::max_element(distance.begin(), distance.end());
    return std::pow(d_.split_penalty, c.views - 1) * mean / seen(f, b);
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

  // The groups of frame j's split into `views` in view order (order[v]: the
  // group view v shows): at a shot's first frame left to right on screen
  // (by their units' mean); after, the order in which most units stay in the
  // view they were in at the last frame (a group's index may change as units
  // move), the first such order counting from the unchanged one.
  using Order = std::array<int, kMaxViews>;
  Order view_order(int j, int views, const Basis& b, bool first,
                   const std::vector<std::uint8_t>& last_view) const {
    const FrameUnits& f = units_[j];
    const std::vector<std::uint8_t>& group = f.split(views);
    Order order{};
    for (int v = 0; v < kMaxViews; ++v) order[v] = v;
    if (views == 1) return order;
    if (first) {
      std::array<double, kMaxViews> x{};
      std::array<int, kMaxViews> n{};
      for (std::size_t k = 0; k < f.units.size(); ++k)
        x[group[k]] += f.units[k].position.dot(b.r), n[group[k]] += 1;
      for (int g = 0; g < views; ++g) x[g] = n[g] > 0 ? x[g] / n[g] : 0;
      std::stable_sort(order.begin(), order.begin() + views,
                       [&](int a, int c) { return x[a] < x[c]; });
      return order;
    }
    Order best = order, trial = order;
    int most = -1;
    do {
      int same = 0;
      for (std::size_t k = 0; k < f.units.size(); ++k) {
        const int was = last_view[f.units[k].unit];
        if (was != 255 && trial[was] == group[k]) ++same;
      }
      if (same > most) most = same, best = trial;
    } while (std::next_permutation(trial.begin(), trial.begin() + views));
    return best;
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
    std::array<ViewState, kMaxViews> state;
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
          const Order order = view_order(j, views, nb, true, last_view);
          for (int v = 0; v < views && !cut; ++v) {
            const auto pts = extents(f, views, order[v]);
            if (pts.empty() || !state[v].set) continue;
            const Fit ideal = fit(pts, nb, lens_[views - 1][v]);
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
        const Order order = view_order(j, views, b, first && !state[0].set, last_view);
        for (int v = 0; v < views; ++v) {
          View& view = fr.views[v];
          view.x0 = static_cast<double>(v) / views;
          view.x1 = static_cast<double>(v + 1) / views;
          const auto pts = extents(f, views, order[v]);
          if (pts.empty()) {
            // Nothing to frame here (its units died): hold the last camera.
            view.camera =
                j > 0 && previous.view_count > v ? previous.views[v].camera : fallback_camera(b);
            continue;
          }
          const Lens& lens = lens_[views - 1][v];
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
        if (views > 1) {
          // Every living unit in the view of its group (the unframed ones
          // with their nearest framed unit's).
          std::array<std::uint8_t, kMaxViews> view_of{};
          for (int v = 0; v < views; ++v) view_of[order[v]] = static_cast<std::uint8_t>(v);
          const std::vector<std::uint8_t>& group = f.split(views);
          fr.unit_view.assign(n, 0);
          for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d p = playback_.position_at(i, times_[j]);
            double d = kInfinity;
            for (std::size_t k = 0; k < f.units.size(); ++k) {
              const double e = (f.units[k].position - p).squaredNorm();
              if (e < d) d = e, fr.unit_view[i] = view_of[group[k]];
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
    v.distance = std::max(lens_[0][0].min_distance, (w.max - w.min).norm());
    return camera_of(v, b, lens_[0][0]);
  }

  const CameraStyle& style_;
  const DirectorStyle& d_;
  const Playback& playback_;
  int fps_, frames_;
  double elevation_ = 0;
  // Per view count, each view's lens (left to right).
  std::array<std::array<Lens, kMaxViews>, kMaxViews> lens_;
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
  std::vector<Extent> extents;
  extents.reserve(all.size());
  for (const Eigen::Vector3d& p : all) extents.emplace_back(p.x(), p.y(), p.z(), 0.0);
  DirectorStyle whole;
  whole.fill = 0.9;
  whole.bottom_clearance = 0;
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
    const Fit f = fit(extents, b, lens);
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
