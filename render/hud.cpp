#include "render/hud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>

#include "render/text_fit.hpp"

namespace micro3d::render {
namespace {

constexpr double kPi = std::numbers::pi;

// Base text sizes as fractions of min(width, height) * font_scale: about
// 19 px at 1280x720 and 29 px at 1920x1080 for the HUD; a tile label is
// relatively bigger because its tile is shown small.
constexpr double kHudFont = 0.027;
constexpr double kTileFont = 0.048;
constexpr double kCardTitle = 0.085;
constexpr double kCardLine = 0.038;
constexpr double kCardMargin = 0.06;
// Floors, before font_scale, for small frames and tiles: below about 9 px
// the smallest HUD text stops being legible in a video.
constexpr double kMinHudPx = 12;
constexpr double kMinTilePx = 11;

// The HUD panel, top to bottom, in units of the base text size. hud_layout
// and draw_hud both walk these, so the rectangles the tests look at are the
// ones that get drawn.
constexpr double kMargin = 0.9;
constexpr double kPad = 0.75;
constexpr double kPanelWidth = 16.5;
// The panel grows, up to this share of the frame's width, until each side's
// controller line fits whole at its size: it is what says who played
// ("evolved member 96 (most damage)"), and a cut one says nothing.
constexpr double kMaxPanelShare = 0.45;
constexpr double kControllerText = 0.78;  // the controller line's size
constexpr double kSwatch = 0.72;          // a side's colour square, and the gap after it
constexpr double kSwatchGap = 0.5;
constexpr double kTitleRow = 1.4;
constexpr double kTimeRow = 1.15;
constexpr double kTimeBar = 0.14;
constexpr double kAfterTime = 0.6;
constexpr double kSideRow = 1.35;
constexpr double kControllerRow = 1.0;  // a side's controller, under its row
constexpr double kLegendRow = 1.05;     // a side's unit types, under its row (mixed sides only)
constexpr double kAfterSides = 0.45;
constexpr double kBarLabelRow = 1.15;
constexpr double kBar = 0.42;
constexpr double kBetweenBars = 0.5;
constexpr double kPanelHeight = 2 * kPad + kTitleRow + kTimeRow + kTimeBar + kAfterTime +
                                2 * kSideRow + kAfterSides + 2 * (kBarLabelRow + kBar) +
                                kBetweenBars;
constexpr double kFooterRow = 1.75;
// The event timeline under the panel: its strip and, inside, its track
// (the strip's padding is kTimelinePad of the track's height each side).
constexpr double kTimelineGap = 0.35;
constexpr double kTimeline = 0.95;
constexpr double kTimelinePad = 0.3;
constexpr double kPillHeight = 1.15;
constexpr double kBannerBand = 3.0;
constexpr double kBannerText = 1.8;

double sane_scale(double s) {
  return std::isfinite(s) && s > 0 ? std::clamp(s, 0.05, 20.0) : 1.0;
}
double clamp01(double v) {
  return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0;
}
double sane_seconds(double t) {
  return std::isfinite(t) ? std::clamp(t, -1e7, 1e7) : 0.0;
}

void set_rgb(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void rounded_rect(cairo_t* cr, double x, double y, double w, double h, double r) {
  r = std::max(0.0, std::min({r, w / 2, h / 2}));
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -kPi / 2, 0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0, kPi / 2);
  cairo_arc(cr, x + r, y + h - r, r, kPi / 2, kPi);
  cairo_arc(cr, x + r, y + r, r, kPi, 3 * kPi / 2);
  cairo_close_path(cr);
}

// cairo_save/restore keep the graphics state but not the current path, so
// the caller's path is copied aside as well; the clip keeps every element
// inside the area even if a layout bound were off.
class Scope {
 public:
  Scope(cairo_t* cr, double w, double h) : cr_(cr), path_(cairo_copy_path(cr)) {
    cairo_save(cr);
    cairo_new_path(cr);
    cairo_rectangle(cr, 0, 0, w, h);
    cairo_clip(cr);
  }
  ~Scope() {
    cairo_restore(cr_);
    cairo_new_path(cr_);
    if (path_->status == CAIRO_STATUS_SUCCESS && path_->num_data > 0) cairo_append_path(cr_, path_);
    cairo_path_destroy(path_);
  }
  Scope(const Scope&) = delete;
  Scope& operator=(const Scope&) = delete;

 private:
  cairo_t* cr_;
  cairo_path_t* path_;
};

bool usable(cairo_t* cr, int width, int height) {
  return cr != nullptr && width > 0 && height > 0 && cairo_status(cr) == CAIRO_STATUS_SUCCESS;
}

// The baseline that centres capitals and digits (about 0.72 em tall in
// common sans faces) on a row's middle.
double baseline_in(double row_top, double row_h, double size) {
  return row_top + row_h / 2 + 0.36 * size;
}

// A rounded track with a fill from its left end to `frac` of its length. The
// fill's rounded right end reaches exactly x + w * frac on the middle line,
// and the clip to the track keeps small fractions a full-height cap.
void draw_bar(cairo_t* cr, const HudRect& r, double frac, const Rgb& fill, double fill_alpha,
              const HudStyle& style) {
  rounded_rect(cr, r.x, r.y, r.w, r.h, r.h / 2);
  set_rgb(cr, style.text, 0.14);
  if (frac <= 0) {
    cairo_fill(cr);
    return;
  }
  cairo_fill_preserve(cr);
  cairo_save(cr);
  cairo_clip(cr);
  rounded_rect(cr, r.x - r.h, r.y, r.h + r.w * frac, r.h, r.h / 2);
  set_rgb(cr, fill, fill_alpha);
  cairo_fill(cr);
  cairo_restore(cr);
}

// A translucent rounded panel with a faint rim, which separates it from a
// background of similar brightness.
void draw_panel(cairo_t* cr, double x, double y, double w, double h, double radius,
                const HudStyle& style) {
  rounded_rect(cr, x, y, w, h, radius);
  set_rgb(cr, style.panel, std::clamp(style.panel_alpha, 0.0, 1.0));
  cairo_fill(cr);
  const double lw = std::max(1.0, 0.05 * radius * 2);
  rounded_rect(cr, x + lw / 2, y + lw / 2, w - lw, h - lw, radius - lw / 2);
  cairo_set_line_width(cr, lw);
  set_rgb(cr, style.text, 0.10);
  cairo_stroke(cr);
}

// The colour of the side whose name begins the outcome ("opponent wins"),
// so the banner is tinted by the winner; neutral text colour otherwise.
Rgb outcome_accent(const HudState& state, const HudStyle& style) {
  std::size_t best = 0;
  Rgb accent = style.text;
  for (int s = 0; s < 2; ++s) {
    const std::string& name = state.side_names[s];
    if (!name.empty() && name.size() > best && state.outcome.compare(0, name.size(), name) == 0) {
      best = name.size();
      accent = style.side_colours[s];
    }
  }
  return accent;
}

// A band across the middle that fades out towards the sides, like a
// broadcast caption: it marks the end without boxing in the scene.
void draw_banner(cairo_t* cr, double w, double y0, double band_h, double text_px,
                 const std::string& text, const Rgb& accent, const HudStyle& style) {
  const double mid_alpha = std::clamp(style.panel_alpha + 0.3, 0.0, 0.9);
  cairo_pattern_t* band = cairo_pattern_create_linear(0, 0, w, 0);
  // Eased stops: a straight ramp would show a visible kink where it meets
  // the flat middle.
  constexpr int kSteps = 6;
  constexpr double kFade = 0.3;  // of the width, at each end
  for (int i = 0; i <= kSteps; ++i) {
    const double t = static_cast<double>(i) / kSteps, a = mid_alpha * t * t * (3 - 2 * t);
    cairo_pattern_add_color_stop_rgba(band, kFade * t, style.panel.r, style.panel.g, style.panel.b,
                                      a);
    cairo_pattern_add_color_stop_rgba(band, 1 - kFade * t, style.panel.r, style.panel.g,
                                      style.panel.b, a);
  }
  cairo_rectangle(cr, 0, y0, w, band_h);
  cairo_set_source(cr, band);
  cairo_fill(cr);
  cairo_pattern_destroy(band);

  const double rule = std::max(1.0, 0.05 * band_h);
  cairo_pattern_t* edge = cairo_pattern_create_linear(0, 0, w, 0);
  cairo_pattern_add_color_stop_rgba(edge, 0.0, accent.r, accent.g, accent.b, 0);
  cairo_pattern_add_color_stop_rgba(edge, 0.5, accent.r, accent.g, accent.b, 0.95);
  cairo_pattern_add_color_stop_rgba(edge, 1.0, accent.r, accent.g, accent.b, 0);
  cairo_rectangle(cr, 0, y0, w, rule);
  cairo_rectangle(cr, 0, y0 + band_h - rule, w, rule);
  cairo_set_source(cr, edge);
  cairo_fill(cr);
  cairo_pattern_destroy(edge);

  TextLine line;
  fit_text(cr, style.font, text, true, text_px, w - 2 * band_h, 0.5, line);
  set_rgb(cr, style.text);
  show_text(cr, style.font, line, w / 2 - line.width() / 2, baseline_in(y0, band_h, line.size));
}

// Centred on the frame, unless that would cover the labels above (ending at
// `clear_from`) or below (starting at `clear_to`) in a small frame.
double banner_top(double h, double band_h, double clear_from, double clear_to) {
  const double centred = h / 2 - band_h / 2;
  const double hi = clear_to - band_h;
  return clear_from <= hi ? std::clamp(centred, clear_from, hi) : centred;
}

// What rows the panel has beyond the fixed ones, and how wide its widest
// controller line is.
struct PanelContent {
  bool controllers = false;  // a controller line under each side's row
  bool legend = false;       // a unit-type row under each side's row (and its controller)
  double controller_em = 0;  // the widest controller line's width in HUD font sizes
  bool timeline = false;     // the event timeline under the panel
};

// The rows under each side's row, and the panel's height, in font sizes.
double under_side_rows(const PanelContent& content) {
  return (content.controllers ? kControllerRow : 0) + (content.legend ? kLegendRow : 0);
}
double panel_height(const PanelContent& content) {
  return kPanelHeight + 2 * under_side_rows(content);
}

// The HUD's base text size in pixels for a frame of w x h and the panel's rows.
double hud_font_px(double w, double h, const HudStyle& style, const PanelContent& content) {
  const double under_row = under_side_rows(content);
  const double panel_em = panel_height(content) + (content.timeline ? kTimelineGap + kTimeline : 0);
  double fs = std::max(kHudFont * std::min(w, h), kMinHudPx) * sane_scale(style.font_scale);
  // Shrinking beats spilling when a large font_scale or an odd aspect ratio
  // would not leave room for the panel, the footer and their margins.
  fs = std::min({fs, h / (panel_em + kFooterRow + 3 * kMargin), w / (kPanelWidth + 2 * kMargin)});
  // A taller panel must still leave the outcome banner its band between
  // the panel and the footer (the plain HUD has that room down to 426x240).
  if (under_row > 0) fs = std::min(fs, h / (panel_em + kFooterRow + kBannerBand + 1 + 3 * kMargin));
  return fs;
}

// Measured at the size the line is drawn, hinting included.
PanelContent panel_content(cairo_t* cr, int width, int height, const HudState& state,
                           const HudStyle& style) {
  PanelContent c{!state.side_controllers[0].empty() || !state.side_controllers[1].empty(),
                 has_type_legend(state), 0, state.timeline && state.game_length > 0};
  if (!c.controllers || width <= 0 || height <= 0) return c;
  const double fs = hud_font_px(width, height, style, c);
  for (const std::string& text : state.side_controllers) {
    if (text.empty()) continue;
    TextLine line;
    fit_text(cr, style.font, text, false, kControllerText * fs, 1e9, 1.0, line);
    c.controller_em = std::max(c.controller_em, line.width() / fs);
  }
  return c;
}

// The panel's width in units of the HUD font: wide enough for the widest
// controller line, within kPanelWidth .. kMaxPanelShare of the frame.
double panel_width(double frame_width, double fs, const PanelContent& content) {
  const double needed = 2 * kPad + kSwatch + kSwatchGap + content.controller_em + 0.1;
  const double most = std::max(kPanelWidth, kMaxPanelShare * frame_width / fs);
  return std::clamp(needed, kPanelWidth, most);
}

// Row positions of the panel, shared by hud_layout and draw_hud.
struct PanelRows {
  HudLayout layout;
  double pad = 0;
  double title_y = 0, time_y = 0, damage_label_y = 0, survival_label_y = 0;
  std::array<double, 2> side_y{};
};

PanelRows panel_rows(int width, int height, const HudStyle& style, PanelContent content) {
  PanelRows rows;
  HudLayout& l = rows.layout;
  if (width <= 0 || height <= 0) return rows;
  const double w = width, h = height;
  const double under_row = under_side_rows(content);
  const double fs = hud_font_px(w, h, style, content);
  l.font_px = fs;
  l.margin = kMargin * fs;
  const double m = l.margin;
  rows.pad = kPad * fs;
  l.panel = {m, m, panel_width(w, fs, content) * fs, panel_height(content) * fs};
  const double x = m + rows.pad, cw = l.panel.w - 2 * rows.pad;
  double y = m + rows.pad;
  rows.title_y = y;
  y += kTitleRow * fs;
  rows.time_y = y;
  y += kTimeRow * fs;
  l.time_bar = {x, y, cw, kTimeBar * fs};
  y += (kTimeBar + kAfterTime) * fs;
  const double row = (kSideRow + under_row) * fs;
  rows.side_y = {y, y + row};
  for (int side = 0; side < 2; ++side) {
    double under = rows.side_y[side] + kSideRow * fs;
    if (content.controllers) {
      l.controller[side] = {x, under, cw, kControllerRow * fs};
      under += kControllerRow * fs;
    }
    if (content.legend) l.legend[side] = {x, under, cw, kLegendRow * fs};
  }
  y += 2 * row + kAfterSides * fs;
  rows.damage_label_y = y;
  y += kBarLabelRow * fs;
  l.damage_bar = {x, y, cw, kBar * fs};
  y += (kBar + kBetweenBars) * fs;
  rows.survival_label_y = y;
  y += kBarLabelRow * fs;
  l.survival_bar = {x, y, cw, kBar * fs};
  l.footer = {m, h - m - kFooterRow * fs, w - 2 * m, kFooterRow * fs};
  double below_panel = l.panel.y + l.panel.h;
  if (content.timeline) {
    const double track = kTimeline * fs / (1 + 2 * kTimelinePad), pad = kTimelinePad * track;
    l.timeline = {l.panel.x + pad, below_panel + kTimelineGap * fs + pad, l.panel.w - 2 * pad,
                  track};
    below_panel = l.timeline.y + l.timeline.h + pad;
  }
  l.banner = {0, banner_top(h, kBannerBand * fs, below_panel + 0.5 * fs, l.footer.y - 0.5 * fs), w,
              kBannerBand * fs};
  return rows;
}

// The event timeline: on a strip of panel, the track `r` the skirmish's
// length, a mark across it at each death in the dead unit's side colour,
// and the playhead, a bright bar at the current time with the time played
// shaded before it.
void draw_timeline(cairo_t* cr, const HudRect& r, const HudState& state, const HudStyle& style) {
  const double pad = kTimelinePad * r.h;
  draw_panel(cr, r.x - pad, r.y - pad, r.w + 2 * pad, r.h + 2 * pad, 0.5 * r.h, style);
  const double len = sane_seconds(state.game_length);
  const double now = len > 0 ? clamp01(sane_seconds(state.game_time) / len) : 0;
  set_rgb(cr, style.text, 0.12);
  cairo_rectangle(cr, r.x, r.y, r.w * now, r.h);
  cairo_fill(cr);
  cairo_set_line_width(cr, std::max(1.5, 0.16 * r.h));
  for (const HudEvent& e : state.deaths) {
    const double x = r.x + r.w * clamp01(e.fraction);
    set_rgb(cr, style.side_colours[e.side & 1]);
    cairo_move_to(cr, x, r.y);
    cairo_line_to(cr, x, r.y + r.h);
    cairo_stroke(cr);
  }
  set_rgb(cr, style.text);
  cairo_rectangle(cr, r.x + r.w * now - 0.12 * r.h, r.y - 0.5 * pad, 0.24 * r.h, r.h + pad);
  cairo_fill(cr);
}

void draw_side_row(cairo_t* cr, const PanelRows& rows, int side, const HudState& state,
                   const HudStyle& style) {
  const HudLayout& l = rows.layout;
  const double fs = l.font_px, row_h = kSideRow * fs, y = rows.side_y[side];
  const double x = l.panel.x + rows.pad, right = l.panel.x + l.panel.w - rows.pad;
  // A side with no units left stays listed but recedes.
  const bool out = state.units[side] > 0 && state.alive[side] <= 0;
  const double alpha = out ? 0.45 : 1.0;

  const double sw = kSwatch * fs;
  rounded_rect(cr, x, y + (row_h - sw) / 2, sw, sw, 0.2 * fs);
  set_rgb(cr, style.side_colours[side], alpha);
  cairo_fill(cr);

  char buf[48];
  std::snprintf(buf, sizeof buf, "alive %d/%d", state.alive[side], state.units[side]);
  TextLine alive;
  fit_text(cr, style.font, buf, std::strlen(buf), false, 0.82 * fs, 0.45 * (right - x), 0.8, alive);
  set_rgb(cr, style.text, 0.78 * alpha);
  show_text(cr, style.font, alive, right - alive.width(), baseline_in(y, row_h, alive.size));

  const double name_x = x + sw + kSwatchGap * fs;
  const std::string& units = state.side_units[side];
  TextLine name;
  fit_text(cr, style.font, units.empty() ? state.side_names[side] : units, true, 0.9 * fs,
           right - alive.width() - 0.6 * fs - name_x, 0.8, name);
  set_rgb(cr, style.text, alpha);
  show_text(cr, style.font, name, name_x, baseline_in(y, row_h, name.size));

  // The controller, under the name, in the side's colour: who played.
  const HudRect& c = l.controller[side];
  if (c.w > 0 && !state.side_controllers[side].empty()) {
    TextLine controller;
    fit_text(cr, style.font, state.side_controllers[side], false, kControllerText * fs,
             right - name_x, 0.7, controller);
    set_rgb(cr, mix(style.side_colours[side], style.text, 0.35), alpha);
    show_text(cr, style.font, controller, name_x, baseline_in(c.y, c.h, controller.size));
  }
}

// A unit type's mesh as a small flat glyph in a size x size box: the dart an
// arrowhead pointing right, the diamond a rhombus.
void draw_glyph(cairo_t* cr, UnitMesh mesh, double x, double y, double size) {
  if (mesh == UnitMesh::kDart) {
    cairo_move_to(cr, x + size, y + size / 2);
    cairo_line_to(cr, x, y + 0.08 * size);
    cairo_line_to(cr, x + 0.3 * size, y + size / 2);
    cairo_line_to(cr, x, y + 0.92 * size);
  } else {
    cairo_move_to(cr, x + size / 2, y);
    cairo_line_to(cr, x + size, y + size / 2);
    cairo_line_to(cr, x + size / 2, y + size);
    cairo_line_to(cr, x, y + size / 2);
  }
  cairo_close_path(cr);
  cairo_fill(cr);
}

// The legend row of a side with its unit types side by side, each a glyph of
// its mesh in the side's colour and "FVulture 3/3", in equal shares of the
// row (a share too narrow shrinks its text, then cuts it).
void draw_legend_row(cairo_t* cr, const PanelRows& rows, int side, const HudState& state,
                     const HudStyle& style) {
  const std::vector<HudUnitType>& types = state.types[side];
  const HudRect& r = rows.layout.legend[side];
  if (types.empty() || r.w <= 0) return;
  const double fs = rows.layout.font_px;
  // Indented to the side's name, past its swatch.
  const double x0 = r.x + 0.72 * fs + 0.5 * fs, right = r.x + r.w;
  const double share = (right - x0) / static_cast<double>(types.size());
  const double glyph = 0.62 * fs, gap = 0.3 * fs;
  char buf[kMaxTextBytes];
  TextLine line;
  for (std::size_t k = 0; k < types.size(); ++k) {
    const HudUnitType& t = types[k];
    const double x = x0 + static_cast<double>(k) * share;
    const double alpha = t.units > 0 && t.alive <= 0 ? 0.45 : 1.0;
    set_rgb(cr, style.side_colours[side], alpha);
    draw_glyph(cr, t.mesh, x, r.y + (r.h - glyph) / 2, glyph);
    const int n = std::snprintf(buf, sizeof buf, "%s %d/%d", t.name.c_str(), t.alive, t.units);
    const std::size_t len = n < 0 ? 0 : std::min<std::size_t>(n, sizeof buf - 1);
    fit_text(cr, style.font, buf, len, false, 0.72 * fs, share - glyph - 2 * gap, 0.8, line);
    set_rgb(cr, style.text, 0.82 * alpha);
    show_text(cr, style.font, line, x + glyph + gap, baseline_in(r.y, r.h, line.size));
  }
}

// A tile's legend of mixed sides on one row from (x, y): per side, per unit
// type, its glyph in the side's colour and its alive count ("> 3  <> 10
// > 3  <> 9"), the sides apart by a wider gap. Items that would pass `max_w`
// are left out, with everything after them. Measures only unless `draw`;
// returns the width used.
double tile_legend(cairo_t* cr, const HudState& state, const HudStyle& style, double fs,
                   double max_w, double x, double y, double row_h, bool draw) {
  const double glyph = 0.62 * fs, gap = 0.22 * fs, between_types = 0.5 * fs, between_sides = fs;
  double used = 0;
  TextLine count;
  char buf[16];
  for (int side = 0; side < 2; ++side) {
    for (std::size_t k = 0; k < state.types[side].size(); ++k) {
      const HudUnitType& t = state.types[side][k];
      const double lead = used == 0 ? 0 : (k == 0 ? between_sides : between_types);
      const int n = std::snprintf(buf, sizeof buf, "%d", t.alive);
      fit_text(cr, style.font, buf, n < 0 ? 0 : static_cast<std::size_t>(n), false, 0.78 * fs,
               max_w, 1.0, count);
      const double item = glyph + gap + count.width();
      if (used + lead + item > max_w) return used;
      const double ix = x + used + lead;
      if (draw) {
        const double alpha = t.units > 0 && t.alive <= 0 ? 0.45 : 1.0;
        set_rgb(cr, style.side_colours[side], alpha);
        draw_glyph(cr, t.mesh, ix, y + (row_h - glyph) / 2, glyph);
        set_rgb(cr, style.text, 0.82 * alpha);
        show_text(cr, style.font, count, ix + glyph + gap, baseline_in(y, row_h, count.size));
      }
      used += lead + item;
    }
  }
  return used;
}

void draw_bar_block(cairo_t* cr, const PanelRows& rows, double label_y, const HudRect& bar,
                    const char* label, double value, const Rgb& fill, const HudStyle& style) {
  const double fs = rows.layout.font_px, row_h = kBarLabelRow * fs;
  const double v = clamp01(value);
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  TextLine num, name;
  fit_text(cr, style.font, buf, std::strlen(buf), true, 0.78 * fs, 0.4 * bar.w, 0.8, num);
  set_rgb(cr, style.text);
  show_text(cr, style.font, num, bar.x + bar.w - num.width(),
            baseline_in(label_y, row_h, num.size));
  fit_text(cr, style.font, label, std::strlen(label), false, 0.75 * fs,
           bar.w - num.width() - 0.5 * fs, 0.8, name);
  set_rgb(cr, style.text, 0.72);
  show_text(cr, style.font, name, bar.x, baseline_in(label_y, row_h, name.size));
  draw_bar(cr, bar, v, fill, 1.0, style);
}

// The bottom-left capsule: the behaviour in a pill of its side's colour, then
// the member line, sized to its text.
void draw_footer(cairo_t* cr, const HudLayout& l, const HudState& state, const HudStyle& style) {
  if (state.behaviour.empty() && state.member.empty()) return;
  const double fs = l.font_px;
  const HudRect& f = l.footer;
  const double pill_h = kPillHeight * fs, inset = (f.h - pill_h) / 2, end_pad = 0.9 * fs;
  const double pill_pad = 0.55 * fs;

  TextLine pill;
  double pill_w = 0;
  if (!state.behaviour.empty()) {
    // A long behaviour must leave room for the member line.
    const double room = state.member.empty() ? f.w - 2 * inset : 0.4 * f.w;
    fit_text(cr, style.font, state.behaviour, true, 0.72 * fs, room - 2 * pill_pad, 0.8, pill);
    pill_w = pill.width() + 2 * pill_pad;
  }
  TextLine member;
  const double member_x = pill_w > 0 ? f.x + inset + pill_w + 0.6 * fs : f.x + end_pad;
  if (!state.member.empty()) {
    fit_text(cr, style.font, state.member, false, 0.82 * fs, f.x + f.w - end_pad - member_x, 0.85,
             member);
  }
  const double box_right =
      member.width() > 0 ? member_x + member.width() + end_pad : f.x + inset + pill_w + inset;
  draw_panel(cr, f.x, f.y, std::min(box_right - f.x, f.w), f.h, f.h / 2, style);

  if (pill_w > 0) {
    const double py = f.y + inset;
    rounded_rect(cr, f.x + inset, py, pill_w, pill_h, pill_h / 2);
    set_rgb(cr, style.side_colours[state.behaviour_side & 1]);
    cairo_fill(cr);
    set_rgb(cr, style.panel);
    show_text(cr, style.font, pill, f.x + inset + pill_pad, baseline_in(py, pill_h, pill.size));
  }
  set_rgb(cr, style.text, 0.92);
  show_text(cr, style.font, member, member_x, baseline_in(f.y, f.h, member.size));
}

// Derived from the panel colour so a restyled HUD and its cards match; the
// vignette pulls the eye to the centred text.
void card_gradients(cairo_t* cr, double w, double h, const HudStyle& style) {
  const Rgb& pc = style.panel;
  cairo_pattern_t* bg = cairo_pattern_create_linear(0, 0, 0, h);
  cairo_pattern_add_color_stop_rgb(bg, 0, std::min(1.0, pc.r + 0.07), std::min(1.0, pc.g + 0.07),
                                   std::min(1.0, pc.b + 0.09));
  cairo_pattern_add_color_stop_rgb(bg, 1, pc.r * 0.4, pc.g * 0.4, pc.b * 0.4);
  cairo_rectangle(cr, 0, 0, w, h);
  cairo_set_source(cr, bg);
  cairo_fill(cr);
  cairo_pattern_destroy(bg);
  const double u = std::min(w, h);
  cairo_pattern_t* vignette =
      cairo_pattern_create_radial(w / 2, h / 2, 0.15 * u, w / 2, h / 2, 0.62 * std::hypot(w, h));
  cairo_pattern_add_color_stop_rgba(vignette, 0, 0, 0, 0, 0);
  cairo_pattern_add_color_stop_rgba(vignette, 1, 0, 0, 0, 0.5);
  cairo_rectangle(cr, 0, 0, w, h);
  cairo_set_source(cr, vignette);
  cairo_fill(cr);
  cairo_pattern_destroy(vignette);
}

// pixman evaluates a radial gradient at full cost per pixel (about 20 ms for
// a 1080p frame). The background is smooth, so drawing it at 1/8 size and
// scaling it up bilinearly looks the same at a fraction of the time.
void draw_card_background(cairo_t* cr, double w, double h, const HudStyle& style) {
  constexpr double kDown = 8;
  const int sw = std::max(2, static_cast<int>(std::ceil(w / kDown)));
  const int sh = std::max(2, static_cast<int>(std::ceil(h / kDown)));
  cairo_surface_t* small = cairo_image_surface_create(CAIRO_FORMAT_RGB24, sw, sh);
  if (cairo_surface_status(small) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(small);
    card_gradients(cr, w, h, style);
    return;
  }
  cairo_t* sc = cairo_create(small);
  cairo_scale(sc, sw / w, sh / h);
  card_gradients(sc, w, h, style);
  cairo_destroy(sc);
  cairo_save(cr);
  cairo_scale(cr, w / sw, h / sh);
  cairo_set_source_surface(cr, small, 0, 0);
  cairo_pattern_t* source = cairo_get_source(cr);
  cairo_pattern_set_filter(source, CAIRO_FILTER_BILINEAR);
  // Edge pixels would otherwise blend with transparent black outside.
  cairo_pattern_set_extend(source, CAIRO_EXTEND_PAD);
  cairo_rectangle(cr, 0, 0, sw, sh);
  cairo_fill(cr);
  cairo_restore(cr);
  cairo_surface_destroy(small);
}

}  // namespace

HudLayout hud_layout(int width, int height, const HudStyle& style) {
  return panel_rows(width, height, style, {}).layout;
}

HudLayout hud_layout(int width, int height, const HudStyle& style, const HudState& state) {
  // A scratch context to measure the controller lines with, as draw_hud does.
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  const PanelContent content = panel_content(cr, width, height, state, style);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return panel_rows(width, height, style, content).layout;
}

bool has_type_legend(const HudState& state) {
  return state.types[0].size() > 1 || state.types[1].size() > 1;
}

void draw_hud(cairo_t* cr, int width, int height, const HudState& state, const HudStyle& style) {
  if (!usable(cr, width, height)) return;
  Scope scope(cr, width, height);
  const bool legend = has_type_legend(state);
  const PanelRows rows =
      panel_rows(width, height, style, panel_content(cr, width, height, state, style));
  const HudLayout& l = rows.layout;
  const double fs = l.font_px;
  const HudRect& p = l.panel;
  const double x = p.x + rows.pad, cw = p.w - 2 * rows.pad;

  draw_panel(cr, p.x, p.y, p.w, p.h, 0.6 * fs, style);

  // The title shows what fits whole: the scenario and its seed, else the
  // scenario alone (a 19-digit seed cut to "seed 16792352..." says nothing).
  TextLine line;
  fit_text(cr, style.font, state.scenario, true, fs, cw, 0.8, line);
  if (line.text == line.buf && !state.scenario_name.empty())
    fit_text(cr, style.font, state.scenario_name, true, fs, cw, 0.8, line);
  set_rgb(cr, style.text);
  show_text(cr, style.font, line, x, baseline_in(rows.title_y, kTitleRow * fs, line.size));

  const double t = sane_seconds(state.game_time), len = sane_seconds(state.game_length);
  char buf[96];
  if (len > 0) {
    std::snprintf(buf, sizeof buf, "t = %.1f s / %.1f s", t, len);
  } else {
    std::snprintf(buf, sizeof buf, "t = %.1f s", t);
  }
  const double speed = state.relative_speed;
  if (std::isfinite(speed) && speed > 0 && std::fabs(speed - 1) > 1e-6) {
    const std::size_t used = std::strlen(buf);
    std::snprintf(buf + used, sizeof buf - used, "   slow %gx", speed);
  }
  fit_text(cr, style.font, buf, std::strlen(buf), false, 0.82 * fs, cw, 0.8, line);
  set_rgb(cr, style.text, 0.75);
  show_text(cr, style.font, line, x, baseline_in(rows.time_y, kTimeRow * fs, line.size));
  draw_bar(cr, l.time_bar, len > 0 ? clamp01(t / len) : 0, style.text, 0.7, style);

  for (int side = 0; side < 2; ++side) {
    draw_side_row(cr, rows, side, state, style);
    if (legend) draw_legend_row(cr, rows, side, state, style);
  }
  draw_bar_block(cr, rows, rows.damage_label_y, l.damage_bar, "damage done", state.damage_done,
                 style.side_colours[0], style);
  draw_bar_block(cr, rows, rows.survival_label_y, l.survival_bar, "survival", state.survival,
                 style.survival_colour, style);

  if (l.timeline.w > 0) draw_timeline(cr, l.timeline, state, style);
  draw_footer(cr, l, state, style);
  if (!state.outcome.empty()) {
    draw_banner(cr, width, l.banner.y, l.banner.h, kBannerText * fs, state.outcome,
                outcome_accent(state, style), style);
  }
}

void draw_tile_label(cairo_t* cr, int width, int height, const HudState& state,
                     const HudStyle& style) {
  if (!usable(cr, width, height)) return;
  Scope scope(cr, width, height);
  const double w = width, h = height;
  double fs = std::max(kTileFont * std::min(w, h), kMinTilePx) * sane_scale(style.font_scale);
  // Two rows (three with the legend of mixed sides) and their padding must
  // fit the tile's height, and a pill and a few characters its width.
  const bool legend = has_type_legend(state);
  fs = std::min({fs, h / (legend ? 6.5 : 5.2), w / 9});
  const double m = 0.6 * fs, pad = 0.5 * fs, row_h = 1.3 * fs, pill_h = 1.05 * fs;
  const double pill_pad = 0.45 * fs, gap = 0.5 * fs;
  const double max_w = w - 2 * m - 2 * pad;

  TextLine member;
  if (!state.member.empty())
    fit_text(cr, style.font, state.member, false, 0.9 * fs, max_w, 0.8, member);
  TextLine pill;
  double pill_w = 0;
  if (!state.behaviour.empty()) {
    fit_text(cr, style.font, state.behaviour, true, 0.74 * fs, 0.6 * max_w - 2 * pill_pad, 0.8,
             pill);
    if (pill.width() > 0) pill_w = pill.width() + 2 * pill_pad;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "t = %.1f s", sane_seconds(state.game_time));
  TextLine time;
  const double time_x = pill_w > 0 ? pill_w + gap : 0;
  fit_text(cr, style.font, buf, std::strlen(buf), false, 0.82 * fs, max_w - time_x, 0.8, time);

  const bool two_rows = member.width() > 0;
  const double legend_w = legend ? tile_legend(cr, state, style, fs, max_w, 0, 0, row_h, false) : 0;
  const double content_w = std::max({member.width(), time_x + time.width(), legend_w});
  const int rows = (two_rows ? 2 : 1) + (legend_w > 0 ? 1 : 0);
  const double panel_h = 2 * pad + rows * row_h;
  draw_panel(cr, m, m, content_w + 2 * pad, panel_h, 0.45 * fs, style);

  const double x = m + pad;
  double y = m + pad;
  if (two_rows) {
    set_rgb(cr, style.text);
    show_text(cr, style.font, member, x, baseline_in(y, row_h, member.size));
    y += row_h;
  }
  if (pill_w > 0) {
    const double py = y + (row_h - pill_h) / 2;
    rounded_rect(cr, x, py, pill_w, pill_h, pill_h / 2);
    set_rgb(cr, style.side_colours[state.behaviour_side & 1]);
    cairo_fill(cr);
    set_rgb(cr, style.panel);
    show_text(cr, style.font, pill, x + pill_pad, baseline_in(py, pill_h, pill.size));
  }
  set_rgb(cr, style.text, 0.78);
  show_text(cr, style.font, time, x + time_x, baseline_in(y, row_h, time.size));
  if (legend_w > 0) tile_legend(cr, state, style, fs, max_w, x, y + row_h, row_h, true);

  if (!state.outcome.empty()) {
    const double band_h = 2.6 * fs;
    draw_banner(cr, w, banner_top(h, band_h, m + panel_h + 0.4 * fs, h), band_h, 1.5 * fs,
                state.outcome, outcome_accent(state, style), style);
  }
}

void draw_card(cairo_t* cr, int width, int height, const std::string& title,
               const std::vector<std::string>& lines, const HudStyle& style) {
  if (!usable(cr, width, height)) return;
  Scope scope(cr, width, height);
  const double w = width, h = height, u = std::min(w, h);

  draw_card_background(cr, w, h, style);

  const double scale = sane_scale(style.font_scale);
  double title_px = kCardTitle * u * scale, line_px = kCardLine * u * scale;
  const double margin = kCardMargin * u, max_w = w - 2 * margin;
  const bool has_title = !title.empty();
  auto block_height = [&](double tp, double lp) {
    return (has_title ? tp * (1.25 + 0.35 + 0.07 + 0.75) : 0) +
           static_cast<double>(lines.size()) * 1.6 * lp;
  };
  const double block = block_height(title_px, line_px);
  if (block > h - 2 * margin && block > 0) {
    const double k = (h - 2 * margin) / block;
    title_px *= k;
    line_px *= k;
  }
  double y = (h - block_height(title_px, line_px)) / 2;

  TextLine line;
  if (has_title) {
    fit_text(cr, style.font, title, true, title_px, max_w, 0.4, line);
    // A title that would be cut ("micro3d paper experiment (quick scal...")
    // breaks at its first ": " instead, the rest its first line.
    const std::size_t colon = title.find(": ");
    if (line.text == line.buf && colon != std::string::npos && colon > 0) {
      std::vector<std::string> more{title.substr(colon + 2)};
      more.insert(more.end(), lines.begin(), lines.end());
      draw_card(cr, width, height, title.substr(0, colon), more, style);
      return;
    }
    set_rgb(cr, style.text);
    show_text(cr, style.font, line, w / 2 - line.width() / 2,
              baseline_in(y, 1.25 * title_px, line.size));
    y += (1.25 + 0.35) * title_px;
    // The two sides' colours under the title: vultures against zealots.
    const double aw = std::min(0.11 * u, max_w / 2), ah = std::max(2.0, 0.07 * title_px);
    cairo_rectangle(cr, w / 2 - aw, y, aw, ah);
    set_rgb(cr, style.side_colours[0]);
    cairo_fill(cr);
    cairo_rectangle(cr, w / 2, y, aw, ah);
    set_rgb(cr, style.side_colours[1]);
    cairo_fill(cr);
    y += (0.07 + 0.75) * title_px;
  }
  for (const std::string& text : lines) {
    fit_text(cr, style.font, text, false, line_px, max_w, 0.6, line);
    set_rgb(cr, style.text, 0.82);
    show_text(cr, style.font, line, w / 2 - line.width() / 2,
              baseline_in(y, 1.6 * line_px, line.size));
    y += 1.6 * line_px;
  }
}

}  // namespace micro3d::render
