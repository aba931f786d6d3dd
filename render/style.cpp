#include "render/style.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "render/render_error.hpp"

namespace micro3d::render {
namespace {

// A strict reader of one mapping: every key read is checked for range, and
// keys nobody read are errors (a typo must not be silently ignored).
class Section {
 public:
  Section(const std::string& file, const YAML::Node& node, std::string path)
      : file_(file), node_(node), path_(std::move(path)) {
    if (!node_.IsMap()) fail(node_, "expected a mapping");
  }
  ~Section() noexcept(false) {
    if (std::uncaught_exceptions()) return;
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!used_.count(key)) fail(kv.first, key_path(key) + ": unknown key");
    }
  }
  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node get(const std::string& key) {
    used_.insert(key);
    return node_[key];
  }
  void number(const std::string& key, double& out, double lo, double hi) {
    if (!has(key)) return;
    const YAML::Node n = get(key);
    try {
      out = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key_path(key) + ": expected a number");
    }
    if (!(out >= lo && out <= hi))
      fail(n, key_path(key) + ": must be between " + num(lo) + " and " + num(hi));
  }
  void integer(const std::string& key, int& out, int lo, int hi) {
    double v = out;
    number(key, v, lo, hi);
    if (v != std::floor(v)) fail(get(key), key_path(key) + ": expected a whole number");
    out = static_cast<int>(v);
  }
  void text(const std::string& key, std::string& out,
            const std::vector<std::string>& choices = {}) {
    if (!has(key)) return;
    const YAML::Node n = get(key);
    if (!n.IsScalar()) fail(n, key_path(key) + ": expected text");
    out = n.as<std::string>();
    if (!choices.empty() && std::find(choices.begin(), choices.end(), out) == choices.end()) {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
      fail(n, key_path(key) + ": '" + out + "' is not one of " + list);
    }
  }
  void flag(const std::string& key, bool& out) {
    if (!has(key)) return;
    const YAML::Node n = get(key);
    try {
      out = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, key_path(key) + ": expected true or false");
    }
  }
  void colour(const std::string& key, Rgb& out) {
    if (!has(key)) return;
    const YAML::Node n = get(key);
    if (!n.IsSequence() || n.size() != 3) fail(n, key_path(key) + ": expected [r, g, b] in 0..1");
    double c[3];
    for (int k = 0; k < 3; ++k) {
      try {
        c[k] = n[k].as<double>();
      } catch (const YAML::Exception&) {
        fail(n, key_path(key) + ": expected [r, g, b] in 0..1");
      }
      if (!(c[k] >= 0 && c[k] <= 1)) fail(n, key_path(key) + ": components must be in 0..1");
    }
    out = {c[0], c[1], c[2]};
  }
  Section section(const std::string& key) { return Section(file_, get(key), key_path(key)); }
  std::string key_path(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& message) const {
    const YAML::Mark m = n.Mark();
    std::string where = file_;
    if (!m.is_null())
      where.append(":")
          .append(std::to_string(m.line + 1))
          .append(":")
          .append(std::to_string(m.column + 1));
    throw BadInput(where + ": " + message);
  }

 private:
  static std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  const std::string& file_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace

RenderStyle load_style(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    throw BadInput(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                   std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  RenderStyle s;
  Section top(path, root, "");
  if (top.has("video")) {
    Section v = top.section("video");
    v.integer("width", s.width, 16, 7680);
    v.integer("height", s.height, 16, 4320);
    v.integer("fps", s.fps, 1, 240);
    v.number("speed", s.speed, 0.01, 1000);
    v.integer("crf", s.crf, 0, 51);
    v.text("preset", s.preset,
           {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower",
            "veryslow"});
    v.integer("samples", s.samples, 1, 16);
    v.number("hold_seconds", s.hold_seconds, 0, 60);
  }
  if (top.has("colours")) {
    Section c = top.section("colours");
    c.colour("player", s.side_colours[0]);
    c.colour("opponent", s.side_colours[1]);
    c.colour("sky_top", s.sky_top);
    c.colour("sky_bottom", s.sky_bottom);
    c.colour("ground", s.ground);
    c.colour("grid", s.grid);
    c.colour("hud_text", s.hud.text);
    c.colour("hud_panel", s.hud.panel);
    c.number("hud_panel_alpha", s.hud.panel_alpha, 0, 1);
  }
  s.hud.side_colours = s.side_colours;
  if (top.has("unit_types")) {
    const YAML::Node types = top.get("unit_types");
    if (!types.IsMap()) top.fail(types, "unit_types: expected a mapping of type names");
    Section all(path, types, "unit_types");
    for (const auto& kv : types) {
      const std::string name = kv.first.as<std::string>();
      Section t = all.section(name);
      UnitTypeStyle ts;
      ts.name = name;
      t.text("mesh", ts.mesh, {"dart", "diamond"});
      t.number("size", ts.size, 1, 10000);
      s.types.push_back(ts);
    }
  }
  if (top.has("scene")) {
    Section sc = top.section("scene");
    sc.number("grid_step", s.grid_step, 1, 1e6);
    sc.number("trail_seconds", s.trail_seconds, 0, 600);
    sc.number("tracer_seconds", s.tracer_seconds, 0.01, 60);
    sc.number("death_flash_seconds", s.death_flash_seconds, 0.01, 60);
    sc.flag("influence_map_targets", s.show_im_targets);
    sc.flag("hud", s.show_hud);
    sc.number("hud_font_scale", s.hud.font_scale, 0.1, 10);
    sc.text("hud_font", s.hud.font);
  }
  if (top.has("camera")) {
    Section c = top.section("camera");
    c.text("mode", s.camera.mode, {"auto", "orbit", "top", "side", "iso", "follow"});
    c.number("elevation_degrees", s.camera.elevation_degrees, -89, 89.9);
    c.number("azimuth_degrees", s.camera.azimuth_degrees, -360, 360);
    c.number("fov_degrees", s.camera.fov_degrees, 5, 120);
    c.number("margin", s.camera.margin, 1, 10);
    c.number("smoothing_seconds", s.camera.smoothing_seconds, 0.001, 60);
    c.number("orbit_degrees_per_second", s.camera.orbit_degrees_per_second, -360, 360);
    c.number("min_radius", s.camera.min_radius, 1, 1e6);
  }
  if (s.width % 2 || s.height % 2)
    throw BadInput(path + ": video.width and video.height must be even (H.264 with yuv420p)");
  return s;
}

}  // namespace micro3d::render
