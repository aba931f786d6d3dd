#include "render/style.hpp"

#include <yaml-cpp/yaml.h>

#include "base/yaml_reader.hpp"
#include "render/frame_sink.hpp"
#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

// Every key of a style file is optional: the defaults are RenderStyle's.
// These read a key into `out` when present; base's MapReader checks range
// and type, names file, line, column and key path, and finish() rejects the
// keys nobody read.
void optional_number(MapReader& m, const std::string& key, double& out, double lo, double hi) {
  if (m.has(key)) out = m.number(key, lo, hi);
}

void optional_integer(MapReader& m, const std::string& key, int& out, int lo, int hi) {
  if (m.has(key)) out = m.integer(key, lo, hi);
}

void optional_flag(MapReader& m, const std::string& key, bool& out) {
  if (!m.has(key)) return;
  const YAML::Node n = m.node(key);
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, out)) m.fail(key, "expected true or false");
}

void optional_colour(MapReader& m, const std::string& key, Rgb& out) {
  if (!m.has(key)) return;
  const YAML::Node n = m.node(key);
  if (!n.IsSequence() || n.size() != 3) m.fail(key, "expected [r, g, b] in 0..1");
  double c[3];
  for (int k = 0; k < 3; ++k) {
    if (!n[k].IsScalar() || !YAML::convert<double>::decode(n[k], c[k]))
      m.fail(key, "expected [r, g, b] in 0..1");
    if (!(c[k] >= 0 && c[k] <= 1)) m.fail(key, "components must be in 0..1");
  }
  out = {c[0], c[1], c[2]};
}

// One of an enum's names, as its value; the error lists the names.
template <typename E, std::size_t N>
E enum_choice(MapReader& m, const std::string& key, const EnumNames<E, N>& names) {
  return *value_named(names, m.choice(key, names_of(names)));
}

void read_video(MapReader v, RenderStyle& s) {
  optional_integer(v, "width", s.width, 16, 7680);
  optional_integer(v, "height", s.height, 16, 4320);
  optional_integer(v, "fps", s.fps, 1, 240);
  optional_number(v, "speed", s.speed, 0.01, 1000);
  optional_integer(v, "crf", s.crf, 0, 51);
  if (v.has("preset")) s.preset = v.choice("preset", x264_presets());
  if (v.has("gif_dither")) s.gif_dither = v.choice("gif_dither", gif_dithers());
  optional_integer(v, "encoder_threads", s.encoder_threads, 1, 64);
  optional_integer(v, "samples", s.samples, 1, 16);
  optional_number(v, "hold_seconds", s.hold_seconds, 0, 60);
  optional_number(v, "slowmo", s.slowmo, 1, 100);
  optional_number(v, "slowmo_seconds", s.slowmo_seconds, 0, 600);
  v.finish();
}

void read_colours(MapReader c, RenderStyle& s) {
  optional_colour(c, "player", s.hud.side_colours[0]);
  optional_colour(c, "opponent", s.hud.side_colours[1]);
  optional_colour(c, "sky_top", s.sky_top);
  optional_colour(c, "sky_bottom", s.sky_bottom);
  optional_colour(c, "ground", s.ground);
  optional_colour(c, "grid", s.grid);
  optional_colour(c, "hud_text", s.hud.text);
  optional_colour(c, "hud_panel", s.hud.panel);
  optional_number(c, "hud_panel_alpha", s.hud.panel_alpha, 0, 1);
  c.finish();
}

// unit_types: a mapping of unit type names to their mesh and size.
void read_unit_types(MapReader all, RenderStyle& s) {
  for (const std::string& name : all.keys()) {
    MapReader t = all.map(name);
    UnitTypeStyle type;
    type.name = name;
    if (t.has("mesh")) type.mesh = enum_choice(t, "mesh", kUnitMeshNames);
    optional_number(t, "size", type.size, 1, 10000);
    t.finish();
    s.types.push_back(type);
  }
  all.finish();
}

void read_scene(MapReader sc, RenderStyle& s) {
  optional_number(sc, "grid_step", s.grid_step, 1, 1e6);
  optional_number(sc, "trail_seconds", s.trail_seconds, 0, 600);
  optional_number(sc, "tracer_seconds", s.tracer_seconds, 0.01, 60);
  optional_number(sc, "death_flash_seconds", s.death_flash_seconds, 0.01, 60);
  optional_flag(sc, "influence_map_targets", s.show_im_targets);
  optional_flag(sc, "hud", s.show_hud);
  optional_number(sc, "min_unit_pixels", s.min_unit_pixels, 0, 1000);
  if (sc.has("inset")) s.inset = enum_choice(sc, "inset", kInsetModeNames);
  optional_number(sc, "inset_fraction", s.inset_fraction, 0.05, 0.5);
  optional_flag(sc, "timeline", s.timeline);
  optional_flag(sc, "rings", s.rings);
  optional_number(sc, "ring_alpha", s.ring_alpha, 0, 1);
  optional_number(sc, "ghost_alpha", s.ghost_alpha, 0.05, 1);
  optional_number(sc, "hud_font_scale", s.hud.font_scale, 0.1, 10);
  if (sc.has("hud_font")) s.hud.font = sc.string("hud_font");
  sc.finish();
}

void read_director(MapReader d, DirectorStyle& s) {
  optional_number(d, "player_weight", s.player_weight, 0, 1e6);
  optional_number(d, "opponent_weight", s.opponent_weight, 0, 1e6);
  optional_number(d, "combat_multiplier", s.combat_multiplier, 1, 1e6);
  optional_number(d, "reach_factor", s.reach_factor, 0, 100);
  optional_number(d, "shot_weight", s.shot_weight, 0, 1e6);
  optional_number(d, "hit_weight", s.hit_weight, 0, 1e6);
  optional_number(d, "death_weight", s.death_weight, 0, 1e6);
  optional_number(d, "event_seconds", s.event_seconds, 0, 600);
  optional_number(d, "frame_threshold", s.frame_threshold, 0, 1e6);
  optional_number(d, "min_shot_seconds", s.min_shot_seconds, 0.1, 600);
  optional_number(d, "max_shot_seconds", s.max_shot_seconds, 0.1, 600);
  optional_integer(d, "azimuths", s.azimuths, 1, 72);
  optional_number(d, "split_penalty", s.split_penalty, 1, 1e6);
  optional_number(d, "foreshortening_floor", s.foreshortening_floor, 0.01, 1);
  optional_integer(d, "max_views", s.max_views, 1, kMaxViews);
  optional_number(d, "reframe_gain", s.reframe_gain, 0.01, 1);
  optional_number(d, "event_gain", s.event_gain, 0.01, 1);
  optional_number(d, "fill", s.fill, 0.1, 1);
  optional_number(d, "bottom_clearance", s.bottom_clearance, 0, 0.45);
  optional_number(d, "min_view_height", s.min_view_height, 1, 1e6);
  optional_number(d, "pan_seconds", s.pan_seconds, 0.001, 60);
  optional_number(d, "cut_distance", s.cut_distance, 0, 1000);
  optional_number(d, "cut_degrees", s.cut_degrees, 0, 180);
  if (s.max_shot_seconds < s.min_shot_seconds)
    d.fail("max_shot_seconds", "must not be less than min_shot_seconds");
  d.finish();
}

void read_paths(MapReader p, RenderStyle& s) {
  optional_integer(p, "width", s.paths_width, 400, 8000);
  optional_integer(p, "height", s.paths_height, 400, 8000);
  optional_number(p, "line_width", s.paths_line_width, 0.1, 20);
  optional_number(p, "side_fraction", s.paths_side_fraction, 0.1, 0.6);
  p.finish();
}

void read_camera(MapReader c, CameraStyle& camera) {
  if (c.has("mode")) camera.mode = enum_choice(c, "mode", kCameraModeNames);
  optional_number(c, "elevation_degrees", camera.elevation_degrees, -89, 89.9);
  optional_number(c, "azimuth_degrees", camera.azimuth_degrees, -360, 360);
  optional_number(c, "fov_degrees", camera.fov_degrees, 5, 120);
  optional_number(c, "margin", camera.margin, 1, 10);
  optional_number(c, "smoothing_seconds", camera.smoothing_seconds, 0.001, 60);
  optional_number(c, "orbit_degrees_per_second", camera.orbit_degrees_per_second, -360, 360);
  optional_number(c, "min_radius", camera.min_radius, 1, 1e6);
  if (c.has("director")) read_director(c.map("director"), camera.director);
  c.finish();
}

}  // namespace

const std::vector<std::string>& x264_presets() {
  static const std::vector<std::string> presets{"ultrafast", "superfast", "veryfast",
                                                "faster",    "fast",      "medium",
                                                "slow",      "slower",    "veryslow"};
  return presets;
}

std::vector<UnitTypeLook> unit_type_looks(const RenderStyle& style,
                                          const std::vector<std::string>& type_names) {
  std::vector<UnitTypeLook> looks;
  for (std::size_t t = 0; t < type_names.size(); ++t) {
    UnitTypeLook look;
    look.mesh = t == 0 ? UnitMesh::kDart : UnitMesh::kDiamond;
    for (const UnitTypeStyle& ts : style.types)
      if (ts.name == type_names[t]) look.mesh = ts.mesh.value_or(look.mesh), look.size = ts.size;
    looks.push_back(look);
  }
  return looks;
}

RenderStyle load_style(const std::string& path) {
  MapReader top(path, load_yaml_file(path), "");
  RenderStyle s;
  if (top.has("video")) read_video(top.map("video"), s);
  if (top.has("colours")) read_colours(top.map("colours"), s);
  if (top.has("unit_types")) read_unit_types(top.map("unit_types"), s);
  if (top.has("scene")) read_scene(top.map("scene"), s);
  if (top.has("camera")) read_camera(top.map("camera"), s.camera);
  if (top.has("paths")) read_paths(top.map("paths"), s);
  top.finish();
  if (s.width % 2 || s.height % 2)
    throw BadInput(path + ": video.width and video.height must be even (H.264 with yuv420p)");
  return s;
}

}  // namespace micro3d::render
