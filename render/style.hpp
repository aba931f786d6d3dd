#pragma once
// How pictures and videos look and are made (configs/render.yaml): every
// default lives in that file; command-line options override it.
#include <optional>
#include <string>
#include <vector>

#include "base/enum_names.hpp"
#include "render/hud.hpp"
#include "render/meshes.hpp"

namespace micro3d::render {

// director chooses shots by what is interesting (render/director.hpp),
// auto frames the living units, orbit circles them, top, side and iso are
// fixed views of the whole skirmish, follow follows one unit
// (render/camera_path.hpp).
enum class CameraMode { kDirector, kAuto, kOrbit, kTop, kSide, kIso, kFollow };
inline constexpr EnumNames<CameraMode, 7> kCameraModeNames{{{CameraMode::kDirector, "director"},
                                                            {CameraMode::kAuto, "auto"},
                                                            {CameraMode::kOrbit, "orbit"},
                                                            {CameraMode::kTop, "top"},
                                                            {CameraMode::kSide, "side"},
                                                            {CameraMode::kIso, "iso"},
                                                            {CameraMode::kFollow, "follow"}}};

// The overview inset: none, a top-down or a side view of the whole
// skirmish in a corner, with the main camera's view drawn on it.
enum class InsetMode { kNone, kTop, kSide };
inline constexpr EnumNames<InsetMode, 3> kInsetModeNames{
    {{InsetMode::kNone, "none"}, {InsetMode::kTop, "top"}, {InsetMode::kSide, "side"}}};

// The most views side by side of the director's split screen.
inline constexpr int kMaxViews = 3;

// A part of a tile the HUD's panel or the inset covers, as fractions of the
// tile's width and height from its top-left corner.
struct CoverRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// The director's scoring and shot rules (camera.director in
// configs/render.yaml; docs/RENDER.md, "The director", says what each does).
struct DirectorStyle {
  // What is interesting: a living unit's score.
  double player_weight = 10;      // a player-side unit, always framed
  double opponent_weight = 1;     // an opponent unit
  double combat_multiplier = 10;  // either, within weapon reach of an enemy
  double reach_factor = 1.0;      // "within reach": this times the larger weapon range
  double shot_weight = 5;         // per shot it fired in the last event_seconds
  double hit_weight = 5;          // per hit it took in the last event_seconds
  double death_weight = 20;       // a unit that died in the last event_seconds
  double event_seconds = 2;       // game seconds an event stays interesting
  double frame_threshold = 5;     // units scoring this or more are framed
  // Shots.
  double min_shot_seconds = 3;   // video seconds; never shorter except at the clip's end
  double max_shot_seconds = 10;  // video seconds; then a different shot
  int azimuths = 8;              // candidate view directions, evenly around from azimuth_degrees
  double split_penalty = 1.2;    // each further view must frame this many times tighter
  double foreshortening_floor = 0.3;  // a direction: cost / the seen length, at least this
  int max_views = 3;           // views of a split screen at most; 1: never split (a comparison)
  double reframe_gain = 0.75;  // after the minimum, change when a shot is this much better
  double event_gain = 0.95;    // the same after a death or the first shot since the shot began
  // Framing and motion.
  double fill = 0.8;               // the framed units span at most this of each axis
  double bottom_clearance = 0.08;  // of a view's height kept clear at the bottom (the footer)
  // What the HUD's panel and the inset cover, kept clear too: set per clip
  // from the layout they are drawn with (make_clip), not a style key.
  std::vector<CoverRect> covered;
  double min_view_height = 250;  // world units: never closer than this is tall
  double pan_seconds = 0.6;      // video seconds: exponential smoothing of a pan
  double cut_distance = 1;       // cut when the next target is this many view heights away
  double cut_degrees = 60;       // or its view direction turns more than this
};

// libx264's presets, fastest first (video.preset, --preset).
const std::vector<std::string>& x264_presets();

struct CameraStyle {
  CameraMode mode = CameraMode::kDirector;
  int follow_unit = 0;            // for follow
  double elevation_degrees = 35;  // above the horizon (auto, orbit, iso)
  double azimuth_degrees = -60;   // around z, from +x
  double fov_degrees = 40;
  double margin = 1.25;                 // framing: radius times this
  double smoothing_seconds = 1.5;       // video seconds for the auto camera to settle
  double orbit_degrees_per_second = 6;  // video seconds
  double min_radius = 300;              // never frame tighter than this (world units)
  DirectorStyle director;
};

struct UnitTypeStyle {
  std::string name;              // unit type name it applies to
  std::optional<UnitMesh> mesh;  // unset: as an unlisted type
  double size = 40;              // world units, nose to tail
};

// How one unit type of a replay is drawn, whichever side its units are on.
struct UnitTypeLook {
  UnitMesh mesh = UnitMesh::kDart;
  double size = 40;  // world units, nose to tail
};

struct RenderStyle {
  int width = 1280, height = 720;
  int fps = 30;
  double speed = 4;  // game seconds per video second
  int crf = 20;
  std::string preset = "veryfast";
  std::string gif_dither = "none";  // .gif: paletteuse's dither (frame_sink.hpp, gif_dithers)
  int encoder_threads = 1;          // .mp4, .webm: the encoder's threads (frame_sink.hpp)
  int samples = 1;                  // MSAA; 1: none, the shaders antialias (scene_renderer.hpp)
  double hold_seconds = 1.5;        // video seconds the last frame is held, with the outcome
  double slowmo = 1;                // game time this many times slower round deaths, first contact
  double slowmo_seconds = 1.5;      // game seconds before and after each of them
  // The sides' colours are hud.side_colours, the one place the scene, its
  // overlay, the HUD and the cards all take them from.
  std::vector<UnitTypeStyle> types;  // unlisted types: dart for the first, diamond after
  Rgb sky_top{0.10, 0.16, 0.28}, sky_bottom{0.55, 0.66, 0.78};
  Rgb ground{0.16, 0.20, 0.18};
  Rgb grid{0.75, 0.82, 0.80};
  double grid_step = 500;    // world units
  double trail_seconds = 6;  // game seconds of trail behind each unit
  double tracer_seconds = 0.4;
  double death_flash_seconds = 0.8;
  bool show_im_targets = false;
  bool show_hud = true;
  double min_unit_pixels = 20;        // a unit is drawn at least this long on screen
  InsetMode inset = InsetMode::kTop;  // with the director; other cameras: none unless --inset
  bool inset_forced = false;          // --inset given: applies to every camera
  double inset_fraction = 0.24;       // the inset's width, of the tile's
  bool timeline = true;               // the event timeline under the HUD
  bool rings = false;                 // weapon reach rings and cooldown arcs of player units
  double ring_alpha = 0.35;
  double ghost_alpha = 0.4;  // compare --overlay: the second replay's units (ghost_overlay.hpp)
  // micro3d-render paths (render/paths.hpp).
  int paths_width = 1200, paths_height = 900;
  double paths_line_width = 1.8;
  double paths_side_fraction = 0.3;  // of the panels' height, the side view's
  CameraStyle camera;
  HudStyle hud;
};

// The look of each of a replay's unit types (its catalog, Metadata::types,
// in order): the style's entry of that name; a type not listed, or listed
// without a mesh, gets the dart if it is the catalog's first type and the
// diamond otherwise, and a type not listed the size 40.
std::vector<UnitTypeLook> unit_type_looks(const RenderStyle& style,
                                          const std::vector<std::string>& type_names);

// Reads a style file; throws BadInput (base's InputError) "FILE:LINE:COL:
// KEY: ..." for anything malformed, out of range or unknown.
RenderStyle load_style(const std::string& path);

}  // namespace micro3d::render
