#pragma once
// The 2D layer drawn with cairo over the 3D picture: the HUD of a skirmish,
// tile labels of a comparison, and the title, caption and closing cards of
// a reel. Everything draws onto a cairo context the caller made for the
// frame (render/image.hpp: cairo ARGB32 on the frame's own pixels).
//
// Every function draws inside (0, 0)-(width, height) of the context's user
// space only (it clips to it as well), leaves the caller's cairo state and
// current path as they were, and sizes everything from
// min(width, height) * font_scale, shrinking further where an element would
// not fit. Text too wide for its place is shrunk a little, then cut with an
// ellipsis.
#include <array>
#include <string>
#include <vector>

#include <cairo.h>

#include "base/colour.hpp"
#include "render/meshes.hpp"

namespace micro3d::render {

struct HudStyle {
  // The sides' colours (player blue, opponent orange) for the whole picture:
  // units, lines and marks in the scene as well as the HUD and the cards.
  std::array<Rgb, 2> side_colours{Rgb{0.25, 0.65, 1.0}, Rgb{1.0, 0.45, 0.25}};
  Rgb survival_colour{0.35, 0.85, 0.55};  // fill of the "survival" bar
  Rgb text{0.95, 0.95, 0.95};
  Rgb panel{0.05, 0.07, 0.10};
  double panel_alpha = 0.55;
  double font_scale = 1.0;           // multiplies sizes derived from min(width, height)
  std::string font = "DejaVu Sans";  // cairo toy font family; empty: "sans-serif"
};

// One unit type of a side in the HUD's legend: its name, the mesh it is
// drawn with (shown as a small glyph) and how many of its units are alive.
struct HudUnitType {
  std::string name;  // "FVulture"
  UnitMesh mesh = UnitMesh::kDart;
  int alive = 0, units = 0;
};

// A death on the event timeline: where in the skirmish, and whose.
struct HudEvent {
  double fraction = 0;  // of game_length, 0..1
  int side = 0;
};

struct HudState {
  double game_time = 0;    // seconds
  double game_length = 0;  // seconds of the whole skirmish; 0: unknown, not shown
  // Short names, which also begin the outcome ("FZealots win") and so pick
  // the banner's colour.
  std::array<std::string, 2> side_names{"player", "opponent"};
  // Each side's row: its units ("3 FVultures") and, under it when not
  // empty, its controller in words ("evolved member 83 (knee)").
  std::array<std::string, 2> side_units{};
  std::array<std::string, 2> side_controllers{};
  std::array<int, 2> alive{}, units{};
  // Each side's unit types. When either side has two or more, the panel has
  // a legend row under each side's row (glyph, name, alive/units per type);
  // otherwise the HUD is the one of a one-type skirmish.
  std::array<std::vector<HudUnitType>, 2> types;
  double damage_done = 0;  // so far, 0..1 (side 0's damage dealt / side 1's total hp)
  double survival = 1;     // so far, 0..1
  std::string member;      // e.g. "member 69 (knee)  damage done 0.035  survival 0.556"
  std::string behaviour;   // e.g. "kiting"
  int behaviour_side = 0;  // the side it describes (the evolved one), whose colour its pill takes
  std::string scenario;    // e.g. "vulture-cloud, seed 42"
  std::string scenario_name;  // "vulture-cloud": the title when `scenario` would be cut
  std::string outcome;        // shown when not empty (the end of a skirmish): "opponent wins"
  // The event timeline under the panel (when `timeline`): the skirmish's
  // length with a mark at each death in its side's colour and the playhead
  // at game_time / game_length.
  bool timeline = false;
  std::vector<HudEvent> deaths;
  // The playback's speed relative to the video's own when not 1 (slow
  // motion, 0.25 for --slowmo 4): shown in the time row.
  double relative_speed = 1;
};

struct HudRect {
  double x = 0, y = 0, w = 0, h = 0;
};

// Where draw_hud puts its fixed-size elements for a frame of width x height,
// in the context's user space. Text-sized elements (the pill, the banner's
// text) are measured while drawing and only bounded by these.
struct HudLayout {
  double font_px = 0;                 // the base text size every element derives from
  double margin = 0;                  // distance of the panel and the footer from the frame edges
  HudRect panel;                      // the top-left panel
  HudRect time_bar;                   // thin progress line of game_time / game_length
  std::array<HudRect, 2> controller;  // each side's controller line (zero size: none)
  std::array<HudRect, 2> legend;      // each side's unit-type row (zero size: no legend)
  HudRect damage_bar;    // track of "damage done"; the fill spans x .. x + w * damage_done
  HudRect survival_bar;  // track of "survival"
  HudRect timeline;      // the event timeline's track, under the panel: a death at fraction f of
                         // the skirmish is marked at x + w f (zero size: no timeline)
  HudRect footer;        // the row the behaviour pill and member line may use
  HudRect banner;        // the band of the outcome banner
};

HudLayout hud_layout(int width, int height, const HudStyle& style);
// The layout of `state`'s HUD: with the controller lines and legend rows
// when it has them.
HudLayout hud_layout(int width, int height, const HudStyle& style, const HudState& state);

// Whether `state` has the unit-type legend: some side has several types.
bool has_type_legend(const HudState& state);

// The HUD of one skirmish, scaled to a frame (or tile) of width x height.
void draw_hud(cairo_t* cr, int width, int height, const HudState& state, const HudStyle& style);

// A compact label for a tile of a comparison grid: the member line, the
// behaviour and, once the skirmish ended, its outcome.
void draw_tile_label(cairo_t* cr, int width, int height, const HudState& state,
                     const HudStyle& style);

// A full-frame card: a title line and up to a few lines below it, centred,
// on a dark background (the reel's title, caption and closing cards).
void draw_card(cairo_t* cr, int width, int height, const std::string& title,
               const std::vector<std::string>& lines, const HudStyle& style);

}  // namespace micro3d::render
