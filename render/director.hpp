#pragma once
// The director camera (--camera director). Design note.
//
// The auto camera frames the bounding sphere of every living unit; when
// vultures kite their zealots apart the sphere grows to kilometres and every
// unit shrinks to the renderer's minimum size. The director instead decides,
// for the whole clip before the first frame (so a still at T is the video's
// frame at T), what is worth looking at, after the StarCraft observer
// programs (SSCAIT's ObserverModule, aiarena's SC2AutoObserver):
//
// 1. Interest. Each living unit scores its side's weight (the player side's
//    high enough that it is always framed), times combat_multiplier when it
//    is within weapon reach of an enemy, plus a weight per shot fired and per
//    hit taken in the last event_seconds; a unit that just died scores
//    death_weight where it died. The units scoring frame_threshold or more
//    are framed (if none does, every living unit is).
// 2. Framing. A view's camera looks from elevation_degrees at a candidate
//    azimuth and sits as close as it can with every framed unit projected
//    inside its window: the viewport less the footer band at the bottom and
//    less the corners the HUD's panel and the inset cover (their rectangles,
//    from their layout), each unit within `fill` of where its ray from the
//    window's middle leaves the window (the exact perspective test per
//    unit, so a wide tile is used for its width and the top between the
//    panel and the inset is used too). A unit is framed whole, nose and
//    tail: the corners of the near face of the cube of half its drawn
//    length round it stay inside the window itself. It aims above its
//    subject point so that the point shows at the window's middle: a unit
//    then moves out along a fixed ray as the camera closes in, and the test
//    stays a bound on the distance.
// 3. Shots. A shot is a view direction and a layout: one view, or a split
//    screen of k (up to max_views) views side by side when the player
//    side's units are in k groups far apart (the k - 1 longest edges of
//    their minimum spanning tree split them; each other framed unit goes
//    with its nearest). Each candidate's cost is the interest-weighted camera
//    distance over the next min_shot_seconds (a split's times split_penalty
//    per view past the first), over how much of the player units' length
//    the direction shows (mean sine of heading to line of sight, at least
//    foreshortening_floor): about the inverse of their drawn length, so at
//    the distance floor, where every direction ties, units are seen from
//    the side, not nose on. The cheapest is shot.
//    A shot lasts at least min_shot_seconds (except at the clip's end: no
//    shot starts closer to it than that) and at most max_shot_seconds, and
//    in between changes when another candidate costs reframe_gain times less
//    (event_gain after a death or the first shot of the skirmish).
// 4. Motion. Within a shot the subject, distance and direction follow their
//    ideal by exponential smoothing with a time constant of pan_seconds of
//    video, solved exactly per frame for an ideal moving linearly between
//    frames (the same motion at any fps); the distance then grows at once to
//    whatever keeps every framed unit inside, so smoothing never loses one.
//    A new shot cuts (jumps) instead of panning when its target is
//    cut_distance view heights away, turns cut_degrees or more, or changes
//    the layout.
#include <vector>

#include <Eigen/Core>

#include "render/camera_path.hpp"
#include "render/playback.hpp"
#include "render/style.hpp"

namespace micro3d::render {

struct Direction {
  std::vector<Framing> framings;  // one per video frame
  std::vector<ShotSpan> shots;
};

// The director's cameras for the video frames showing game times `times`
// of `playback`, in a tile of width/height `aspect`.
Direction direct(const CameraStyle& style, const Playback& playback, int fps,
                 const std::vector<double>& times, double aspect);

// The overview inset's fixed camera: everything the skirmish covers, seen
// from above (or the side) as closely as it fits a viewport of `aspect`.
Camera overview_camera(const Playback& playback, InsetMode mode, double fov_degrees, double aspect);

// One unit as the director sees it at a moment.
struct ScoredUnit {
  int unit = 0;
  int side = 0;
  bool living = true;  // false: died in the last event_seconds, at its last position
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d heading = Eigen::Vector3d::UnitX();  // a unit vector
  double radius = 0;  // half its drawn length (world units): the whole unit is framed
  double interest = 0;
};

// The units the director frames at game time t, with their interest
// (step 1 above), in unit order.
std::vector<ScoredUnit> framed_units(const DirectorStyle& style, const Playback& playback,
                                     double t);

}  // namespace micro3d::render
