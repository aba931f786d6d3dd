#include "render/hud.hpp"

#include <gtest/gtest.h>

#include <memory>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace micro3d::render {
namespace {

struct Px {
  int r = 0, g = 0, b = 0;
};

// A frame as micro3d-render has it (render/image.hpp), wrapped in a cairo
// surface the way the renderer does, so the tests draw on the real layout.
class Canvas {
 public:
  Canvas(int w, int h) : image_(w, h) {
    surface_ = cairo_image_surface_create_for_data(image_.pixels.data(), CAIRO_FORMAT_ARGB32, w, h,
                                                   image_.stride);
    cr_ = cairo_create(surface_);
  }
  ~Canvas() {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() { return cr_; }
  int width() const { return image_.width; }
  int height() const { return image_.height; }

  void fill(Px c) {
    for (int y = 0; y < image_.height; ++y) {
      std::uint8_t* row = image_.row(y);
      for (int x = 0; x < image_.width; ++x) {
        row[4 * x + 0] = static_cast<std::uint8_t>(c.b);
        row[4 * x + 1] = static_cast<std::uint8_t>(c.g);
        row[4 * x + 2] = static_cast<std::uint8_t>(c.r);
        row[4 * x + 3] = 255;
      }
    }
    cairo_surface_mark_dirty(surface_);
  }
  // A sky-like vertical gradient, as behind the HUD in a real frame.
  void sky() {
    for (int y = 0; y < image_.height; ++y) {
      const double t = static_cast<double>(y) / image_.height;
      fill_row(y, Px{static_cast<int>(70 + 110 * t), static_cast<int>(130 + 90 * t),
                     static_cast<int>(205 + 40 * t)});
    }
    cairo_surface_mark_dirty(surface_);
  }
  Px at(int x, int y) {
    cairo_surface_flush(surface_);
    const std::uint8_t* p = image_.row(y) + 4 * x;
    return Px{p[2], p[1], p[0]};
  }

 private:
  void fill_row(int y, Px c) {
    std::uint8_t* row = image_.row(y);
    for (int x = 0; x < image_.width; ++x) {
      row[4 * x + 0] = static_cast<std::uint8_t>(c.b);
      row[4 * x + 1] = static_cast<std::uint8_t>(c.g);
      row[4 * x + 2] = static_cast<std::uint8_t>(c.r);
      row[4 * x + 3] = 255;
    }
  }
  Image image_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

constexpr Px kSky{120, 170, 230};

bool close_to(Px p, const Rgb& c, int tol = 3) {
  return std::abs(p.r - static_cast<int>(std::lround(c.r * 255))) <= tol &&
         std::abs(p.g - static_cast<int>(std::lround(c.g * 255))) <= tol &&
         std::abs(p.b - static_cast<int>(std::lround(c.b * 255))) <= tol;
}
bool same(Px a, Px b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}
double luma(Px p) {
  return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
}

HudState sample_state() {
  HudState s;
  s.game_time = 12.3;
  s.game_length = 60;
  s.side_names = {"vultures", "zealots"};
  s.alive = {3, 2};
  s.units = {3, 5};
  s.damage_done = 0.42;
  s.survival = 0.8;
  s.member = "member 69 (knee)  damage done 0.035  survival 0.556";
  s.behaviour = "kiting";
  s.scenario = "vulture-cloud, seed 42";
  return s;
}

// The last x on the bar's middle line painted in `colour`, or -1.
int fill_end(Canvas& c, const HudRect& bar, const Rgb& colour) {
  const int y = static_cast<int>(bar.y + bar.h / 2);
  int last = -1;
  for (int x = static_cast<int>(bar.x); x < static_cast<int>(bar.x + bar.w); ++x) {
    if (close_to(c.at(x, y), colour)) last = x;
  }
  return last;
}

TEST(HudLayout, ScalesWithTheFrameAndFontScale) {
  const HudStyle style;
  const HudLayout a = hud_layout(1280, 720, style), b = hud_layout(1920, 1080, style);
  EXPECT_GT(a.font_px, 10);
  EXPECT_NEAR(b.font_px / a.font_px, 1.5, 1e-9);
  HudStyle big = style;
  big.font_scale = 1.5;
  EXPECT_NEAR(hud_layout(1280, 720, big).font_px, b.font_px, 1e-9);
  for (const HudLayout& l : {a, b, hud_layout(640, 360, style), hud_layout(426, 240, style)}) {
    EXPECT_LT(l.damage_bar.y + l.damage_bar.h, l.survival_bar.y);
    EXPECT_LE(l.survival_bar.y + l.survival_bar.h, l.panel.y + l.panel.h);
    EXPECT_LT(l.panel.y + l.panel.h, l.banner.y);
    EXPECT_LT(l.banner.y + l.banner.h, l.footer.y);
  }
  // A huge font scale shrinks back to what fits instead of spilling.
  HudStyle huge = style;
  huge.font_scale = 10;
  const HudLayout h = hud_layout(640, 360, huge);
  EXPECT_LE(h.panel.x + h.panel.w, 640);
  EXPECT_LE(h.footer.y + h.footer.h, 360);
  EXPECT_GE(h.panel.y + h.panel.h, 0);
}

TEST(Hud, DamageBarFillFollowsTheFraction) {
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}, std::pair{640, 360}}) {
    const HudStyle style;
    const HudLayout l = hud_layout(w, h, style);
    std::vector<int> ends;
    for (double f : {0.25, 0.75}) {
      Canvas c(w, h);
      c.sky();
      HudState s = sample_state();
      s.damage_done = f;
      draw_hud(c.cr(), w, h, s, style);
      const int end = fill_end(c, l.damage_bar, style.side_colours[0]);
      ASSERT_GE(end, 0) << w << "x" << h << " fraction " << f;
      EXPECT_NEAR(end, l.damage_bar.x + f * l.damage_bar.w, 2.0) << w << "x" << h;
      // The start of the track is filled, the far end is not.
      const int y = static_cast<int>(l.damage_bar.y + l.damage_bar.h / 2);
      EXPECT_TRUE(close_to(c.at(static_cast<int>(l.damage_bar.x + l.damage_bar.h), y),
                           style.side_colours[0]));
      EXPECT_FALSE(
          close_to(c.at(static_cast<int>(l.damage_bar.x + l.damage_bar.w - l.damage_bar.h), y),
                   style.side_colours[0], 20));
      ends.push_back(end);
    }
    EXPECT_NEAR(ends[1] - ends[0], 0.5 * l.damage_bar.w, 3.0);
  }
}

TEST(Hud, SurvivalBarFillFollowsTheFraction) {
  const HudStyle style;
  const HudLayout l = hud_layout(1280, 720, style);
  for (double f : {0.1, 0.6}) {
    Canvas c(1280, 720);
    c.sky();
    HudState s = sample_state();
    s.survival = f;
    draw_hud(c.cr(), 1280, 720, s, style);
    EXPECT_NEAR(fill_end(c, l.survival_bar, style.survival_colour),
                l.survival_bar.x + f * l.survival_bar.w, 2.0);
  }
}

TEST(Hud, EmptyAndFullBars) {
  const HudStyle style;
  const HudLayout l = hud_layout(1280, 720, style);
  Canvas c(1280, 720);
  c.sky();
  HudState s = sample_state();
  s.damage_done = 0;
  s.survival = 1;
  draw_hud(c.cr(), 1280, 720, s, style);
  EXPECT_EQ(fill_end(c, l.damage_bar, style.side_colours[0]), -1);
  EXPECT_NEAR(fill_end(c, l.survival_bar, style.survival_colour),
              l.survival_bar.x + l.survival_bar.w, 3.0);
}

TEST(Hud, PanelDarkensWhatIsBehindIt) {
  const HudStyle style;
  const HudLayout l = hud_layout(1280, 720, style);
  Canvas c(1280, 720);
  c.fill(kSky);
  draw_hud(c.cr(), 1280, 720, sample_state(), style);
  // In the panel's left padding, clear of text and of the rim.
  const Px inside = c.at(static_cast<int>(l.panel.x + 0.3 * l.font_px),
                         static_cast<int>(l.panel.y + 0.5 * l.panel.h));
  const double a = style.panel_alpha;
  EXPECT_NEAR(inside.r, kSky.r * (1 - a) + 255 * style.panel.r * a, 3);
  EXPECT_NEAR(inside.g, kSky.g * (1 - a) + 255 * style.panel.g * a, 3);
  EXPECT_NEAR(inside.b, kSky.b * (1 - a) + 255 * style.panel.b * a, 3);
  EXPECT_LT(luma(inside), 0.6 * luma(kSky));
  // Just right of the panel the sky is untouched.
  EXPECT_TRUE(same(c.at(static_cast<int>(l.panel.x + l.panel.w + 3),
                        static_cast<int>(l.panel.y + 0.5 * l.panel.h)),
                   kSky));
}

TEST(Hud, FooterShowsBehaviourPillInSideColour) {
  const HudStyle style;
  const HudLayout l = hud_layout(1280, 720, style);
  Canvas c(1280, 720);
  c.fill(kSky);
  draw_hud(c.cr(), 1280, 720, sample_state(), style);
  int pill = 0;
  const int y = static_cast<int>(l.footer.y + 0.3 * l.footer.h);
  for (int x = 0; x < 1280; ++x) pill += close_to(c.at(x, y), style.side_colours[0]) ? 1 : 0;
  EXPECT_GT(pill, 2 * l.font_px);  // "kiting" and its padding

  // The behaviour of an evolved opponent (a zealot run) is in its colour.
  HudState zealots = sample_state();
  zealots.behaviour_side = 1;
  Canvas z(1280, 720);
  z.fill(kSky);
  draw_hud(z.cr(), 1280, 720, zealots, style);
  int theirs = 0, ours = 0;
  for (int x = 0; x < 1280; ++x) {
    theirs += close_to(z.at(x, y), style.side_colours[1]) ? 1 : 0;
    ours += close_to(z.at(x, y), style.side_colours[0]) ? 1 : 0;
  }
  EXPECT_GT(theirs, 2 * l.font_px);
  EXPECT_EQ(ours, 0);

  HudState none = sample_state();
  none.member.clear();
  none.behaviour.clear();
  Canvas d(1280, 720);
  d.fill(kSky);
  draw_hud(d.cr(), 1280, 720, none, style);
  for (int x = 0; x < 1280; x += 3) {
    EXPECT_TRUE(same(d.at(x, static_cast<int>(l.footer.y + l.footer.h / 2)), kSky));
  }
}

TEST(Hud, OutcomeBannerOnlyWhenSet) {
  const HudStyle style;
  const HudLayout l = hud_layout(1280, 720, style);
  auto changed_in_band = [&](const std::string& outcome) {
    Canvas c(1280, 720);
    c.fill(kSky);
    HudState s = sample_state();
    s.outcome = outcome;
    draw_hud(c.cr(), 1280, 720, s, style);
    int n = 0;
    for (int y = static_cast<int>(l.banner.y); y < static_cast<int>(l.banner.y + l.banner.h); ++y) {
      for (int x = 0; x < 1280; ++x) n += same(c.at(x, y), kSky) ? 0 : 1;
    }
    return n;
  };
  EXPECT_EQ(changed_in_band(""), 0);
  const int with = changed_in_band("zealots win");
  EXPECT_GT(with, static_cast<int>(0.5 * l.banner.w * l.banner.h));
}

TEST(Hud, BannerTextIsCentredAndBright) {
  const HudStyle style;
  const HudLayout l = hud_layout(1280, 720, style);
  Canvas c(1280, 720);
  c.fill(kSky);
  HudState s = sample_state();
  s.outcome = "vultures win";
  draw_hud(c.cr(), 1280, 720, s, style);
  int lo = 1280, hi = -1;
  const int y0 = static_cast<int>(l.banner.y + 0.2 * l.banner.h);
  const int y1 = static_cast<int>(l.banner.y + 0.8 * l.banner.h);
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < 1280; ++x) {
      if (luma(c.at(x, y)) > 200) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  }
  ASSERT_GE(hi, 0);
  EXPECT_NEAR(lo, 1280 - 1 - hi, 4);
}

// A title that would be cut shows the scenario alone, whole, rather than
// "seed 66863168..."; one that fits keeps its seed.
TEST(Hud, TitleShowsWhatFitsWhole) {
  auto draw = [](const std::string& scenario, const std::string& name) {
    auto c = std::make_unique<Canvas>(1280, 720);
    c->fill(kSky);
    HudState s = sample_state();
    s.scenario = scenario;
    s.scenario_name = name;
    draw_hud(c->cr(), 1280, 720, s, HudStyle{});
    return c;
  };
  auto same_image = [](Canvas& a, Canvas& b) {
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x)
        if (!same(a.at(x, y), b.at(x, y))) return false;
    return true;
  };
  const std::string name = "mixed-clump-in-cloud";
  auto cut = draw(name + ", seed 6686316862349291755", name);
  auto alone = draw(name, "");
  EXPECT_TRUE(same_image(*cut, *alone));
  auto fits = draw(name + ", seed 42", name);
  EXPECT_FALSE(same_image(*fits, *alone));
}

TEST(Hud, LongStringsStayInside) {
  HudStyle style;
  HudState s = sample_state();
  s.member.clear();
  for (int i = 0; i < 40; ++i) s.member += "member 69 (knee) damage done 0.035 ";
  s.behaviour = "kiting-and-retreating-and-regrouping-again-and-again-forever";
  s.scenario = std::string(300, 'W');
  s.side_names = {std::string(200, 'M'), "z\xC3\xA9lotes " + std::string(100, 'Z')};
  s.outcome = "the zealots win after a very long and eventful skirmish of " + std::string(200, 'x');
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}, std::pair{426, 240}}) {
    const HudLayout l = hud_layout(w, h, style);
    Canvas c(w, h);
    c.fill(kSky);
    draw_hud(c.cr(), w, h, s, style);
    // The footer and the panel keep a margin from the right edge; the
    // banner fades to nothing there.
    const int edge = static_cast<int>(std::ceil(l.margin * 0.5));
    int outside = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = w - edge; x < w; ++x) {
        if (y >= std::floor(l.banner.y) && y < std::ceil(l.banner.y + l.banner.h)) continue;
        outside += same(c.at(x, y), kSky) ? 0 : 1;
      }
    }
    EXPECT_EQ(outside, 0) << w << "x" << h;
    // Text was drawn in the footer (shortened, not dropped).
    int text = 0;
    for (int x = 0; x < w; ++x) {
      text += luma(c.at(x, static_cast<int>(l.footer.y + l.footer.h / 2))) > 200 ? 1 : 0;
    }
    EXPECT_GT(text, 0) << w << "x" << h;
  }
}

// Both sides 3 FVulture + 10 FZealot, a few of them dead.
HudState mixed_state() {
  HudState s = sample_state();
  s.units = {13, 13};
  s.alive = {11, 9};
  s.types[0] = {{"FVulture", UnitMesh::kDart, 3, 3}, {"FZealot", UnitMesh::kDiamond, 8, 10}};
  s.types[1] = {{"FVulture", UnitMesh::kDart, 1, 3}, {"FZealot", UnitMesh::kDiamond, 8, 10}};
  return s;
}

TEST(HudLegend, OnlyWhenASideHasSeveralTypes) {
  const HudStyle style;
  HudState one = sample_state();
  one.types[0] = {{"FVulture", UnitMesh::kDart, 3, 3}};
  one.types[1] = {{"FZealot", UnitMesh::kDiamond, 2, 5}};
  EXPECT_FALSE(has_type_legend(one));
  EXPECT_TRUE(has_type_legend(mixed_state()));
  // One type a side: the panel of a one-type skirmish, no legend rows.
  const HudLayout plain = hud_layout(1280, 720, style),
                  with_one = hud_layout(1280, 720, style, one);
  EXPECT_EQ(with_one.panel.h, plain.panel.h);
  EXPECT_EQ(with_one.damage_bar.y, plain.damage_bar.y);
  EXPECT_EQ(with_one.legend[0].w, 0);
  // Several: a row under each side's, inside a taller panel, above the bars.
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}, std::pair{426, 240}}) {
    const HudLayout l = hud_layout(w, h, style, mixed_state());
    EXPECT_GT(l.panel.h,
              hud_layout(w, h, style).panel.h * l.font_px / hud_layout(w, h, style).font_px);
    EXPECT_LT(l.legend[0].y + l.legend[0].h, l.legend[1].y + 1e-9);
    EXPECT_LT(l.legend[1].y + l.legend[1].h, l.damage_bar.y);
    EXPECT_GE(l.legend[0].x, l.panel.x);
    EXPECT_LE(l.legend[0].x + l.legend[0].w, l.panel.x + l.panel.w);
    EXPECT_LE(l.survival_bar.y + l.survival_bar.h, l.panel.y + l.panel.h);
    EXPECT_LT(l.panel.y + l.panel.h, l.banner.y);
    EXPECT_LT(l.banner.y + l.banner.h, l.footer.y);
    EXPECT_LE(l.footer.y + l.footer.h, h);
  }
}

TEST(HudLegend, NamesEachTypeWithItsGlyphInTheSideColour) {
  const HudStyle style;
  const HudState s = mixed_state();
  const HudLayout l = hud_layout(1280, 720, style, s);
  Canvas c(1280, 720);
  c.fill(kSky);
  draw_hud(c.cr(), 1280, 720, s, style);
  for (int side = 0; side < 2; ++side) {
    const HudRect& r = l.legend[side];
    int glyph = 0, text = 0;
    for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h); ++y)
      for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w); ++x) {
        const Px p = c.at(x, y);
        if (close_to(p, style.side_colours[side], 40)) ++glyph;
        if (luma(p) > 150) ++text;
      }
    // Two glyphs in boxes of 0.62 x 0.62 font sizes (the arrowhead fills
    // 0.29 of its box, the rhombus half), and text for both types.
    const double box = 0.62 * 0.62 * l.font_px * l.font_px;
    EXPECT_GT(glyph, 0.6 * box) << side;
    EXPECT_GT(text, 2 * l.font_px) << side;
    // Glyphs in both halves of the row: one per type.
    for (double half : {0.0, 0.5}) {
      int n = 0;
      for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h); ++y)
        for (int x = static_cast<int>(r.x + half * r.w);
             x < static_cast<int>(r.x + (half + 0.5) * r.w); ++x)
          n += close_to(c.at(x, y), style.side_colours[side], 40) ? 1 : 0;
      EXPECT_GT(n, 0.2 * box) << side << " " << half;
    }
  }
}

TEST(HudLegend, ManyAndLongTypeNamesStayInTheirRow) {
  HudStyle style;
  HudState s = mixed_state();
  for (int side = 0; side < 2; ++side)
    for (int k = 0; k < 4; ++k)
      s.types[side].push_back(
          {"AVeryLongUnitTypeName" + std::string(60, 'X'), UnitMesh::kDiamond, 1, 100000});
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}, std::pair{426, 240}}) {
    const HudLayout l = hud_layout(w, h, style, s);
    Canvas c(w, h), short_names(w, h);
    c.fill(kSky);
    short_names.fill(kSky);
    draw_hud(c.cr(), w, h, s, style);
    draw_hud(short_names.cr(), w, h, mixed_state(), style);
    for (int side = 0; side < 2; ++side) {
      const HudRect& r = l.legend[side];
      // Right of the row, to the panel's edge: the panel alone, as with
      // short names (same layout), so no text spilled past the row.
      int spilled = 0, text = 0;
      for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h); ++y) {
        for (int x = static_cast<int>(std::ceil(r.x + r.w)); x < w; ++x)
          spilled += same(c.at(x, y), short_names.at(x, y)) ? 0 : 1;
        for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w); ++x)
          text += luma(c.at(x, y)) > 150 ? 1 : 0;
      }
      EXPECT_EQ(spilled, 0) << w << "x" << h << " side " << side;
      EXPECT_GT(text, 0) << w << "x" << h << " side " << side;  // shortened, not dropped
    }
    EXPECT_LE(l.panel.x + l.panel.w, w);
    EXPECT_LE(l.footer.y + l.footer.h, h);
  }
}

TEST(TileLabel, DrawsNothingOutsideItsTile) {
  HudStyle style;
  HudState s = sample_state();
  s.member = std::string(500, 'W');
  s.outcome = "zealots win";
  for (bool caller_clips : {true, false}) {
    Canvas c(1920, 1080);
    c.fill(kSky);
    cairo_save(c.cr());
    cairo_translate(c.cr(), 640, 360);
    if (caller_clips) {
      cairo_rectangle(c.cr(), 0, 0, 640, 360);
      cairo_clip(c.cr());
    }
    draw_tile_label(c.cr(), 640, 360, s, style);
    cairo_restore(c.cr());
    int inside = 0, outside = 0;
    for (int y = 0; y < 1080; ++y) {
      for (int x = 0; x < 1920; ++x) {
        const bool changed = !same(c.at(x, y), kSky);
        const bool in = x >= 640 && x < 1280 && y >= 360 && y < 720;
        (in ? inside : outside) += changed ? 1 : 0;
      }
    }
    EXPECT_EQ(outside, 0) << "caller clips: " << caller_clips;
    EXPECT_GT(inside, 1000);
  }
}

TEST(TileLabel, LabelAtTopLeftAndBannerOnlyWhenSet) {
  const HudStyle style;
  auto draw = [&](Canvas& c, const std::string& outcome) {
    c.fill(kSky);
    HudState s = sample_state();
    s.outcome = outcome;
    draw_tile_label(c.cr(), 640, 360, s, style);
  };
  Canvas a(640, 360), b(640, 360);
  draw(a, "");
  draw(b, "vultures win");
  EXPECT_FALSE(same(a.at(15, 15), kSky));  // the label's panel
  EXPECT_TRUE(same(a.at(630, 350), kSky));
  int a_mid = 0, b_mid = 0;
  for (int x = 0; x < 640; ++x) {
    a_mid += same(a.at(x, 180), kSky) ? 0 : 1;
    b_mid += same(b.at(x, 180), kSky) ? 0 : 1;
  }
  EXPECT_EQ(a_mid, 0);
  EXPECT_GT(b_mid, 320);
}

TEST(TileLabel, MixedSidesAddAGlyphRowThatStaysInTheTile) {
  const HudStyle style;
  HudState many = mixed_state();
  for (int k = 0; k < 6; ++k) many.types[1].push_back({"Extra", UnitMesh::kDart, 100000, 100000});
  for (const auto& [w, h] : {std::pair{640, 360}, std::pair{426, 240}, std::pair{212, 120}}) {
    for (const HudState& s : {mixed_state(), many}) {
      Canvas c(w + 40, h + 40);
      c.fill(kSky);
      cairo_save(c.cr());
      cairo_translate(c.cr(), 20, 20);
      draw_tile_label(c.cr(), w, h, s, style);
      cairo_restore(c.cr());
      int outside = 0;
      std::array<int, 2> glyphs{};
      for (int y = 0; y < h + 40; ++y)
        for (int x = 0; x < w + 40; ++x) {
          const Px p = c.at(x, y);
          const bool in = x >= 20 && x < 20 + w && y >= 20 && y < 20 + h;
          if (!in) outside += same(p, kSky) ? 0 : 1;
          for (int side = 0; side < 2; ++side)
            glyphs[side] += in && close_to(p, style.side_colours[side], 40) ? 1 : 0;
        }
      EXPECT_EQ(outside, 0) << w << "x" << h;
      // Both sides' glyphs (the player's pill is in its colour as well).
      EXPECT_GT(glyphs[1], 0) << w << "x" << h;
    }
  }
  // One type a side: no glyph of the opponent's colour in the label.
  Canvas c(640, 360);
  c.fill(kSky);
  draw_tile_label(c.cr(), 640, 360, sample_state(), style);
  int orange = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 640; ++x) orange += close_to(c.at(x, y), style.side_colours[1], 40) ? 1 : 0;
  EXPECT_EQ(orange, 0);
}

TEST(Card, FillsTheAreaAndCentresTheTitle) {
  const HudStyle style;
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}}) {
    for (bool with_lines : {false, true}) {
      Canvas c(w, h);
      const Px magenta{255, 0, 255};
      c.fill(magenta);
      std::vector<std::string> lines;
      if (with_lines) lines = {"vulture-cloud, seed 42", "member 69 (knee)", "kiting"};
      draw_card(c.cr(), w, h, "Vultures vs zealots", lines, style);
      int untouched = 0, lo = w, hi = -1, top = h, bottom = -1;
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const Px p = c.at(x, y);
          untouched += same(p, magenta) ? 1 : 0;
          if (luma(p) > 128) {
            lo = std::min(lo, x);
            hi = std::max(hi, x);
            top = std::min(top, y);
            bottom = std::max(bottom, y);
          }
        }
      }
      EXPECT_EQ(untouched, 0);
      ASSERT_GE(hi, 0);
      EXPECT_NEAR(lo, w - 1 - hi, 0.01 * w) << w << "x" << h << " lines " << with_lines;
      EXPECT_NEAR(top, h - 1 - bottom, 0.06 * h) << w << "x" << h << " lines " << with_lines;
      EXPECT_GT(hi - lo, 0.3 * w);  // a big title
    }
  }
}

// A title too long for the card breaks at its first ": ", the rest becoming
// the first line, rather than being cut; a title that fits stays whole.
TEST(Card, ALongTitleBreaksAtItsColon) {
  const HudStyle style;
  const std::string head = "micro3d paper experiment (quick scale)";
  const std::string rest = "P_last's extremes and knee, the zealot run's extremes, every scenario";
  Canvas broken(640, 360), expected(640, 360), whole(640, 360), short_title(640, 360);
  draw_card(broken.cr(), 640, 360, head + ": " + rest, {"a line"}, style);
  draw_card(expected.cr(), 640, 360, head, {rest, "a line"}, style);
  int differ = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 640; ++x) differ += !same(broken.at(x, y), expected.at(x, y));
  EXPECT_EQ(differ, 0);
  draw_card(whole.cr(), 640, 360, "run: 3", {"a line"}, style);
  draw_card(short_title.cr(), 640, 360, "run", {"3", "a line"}, style);
  differ = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 640; ++x) differ += !same(whole.at(x, y), short_title.at(x, y));
  EXPECT_GT(differ, 0);
}

TEST(Card, LongLinesShrinkToFit) {
  const HudStyle style;
  Canvas c(1280, 720);
  c.fill(Px{255, 0, 255});
  const std::string long_line(400, 'W');
  std::vector<std::string> lines(12, "a rather long caption line that goes on and on and on, " +
                                         std::string("and then some more words to overflow"));
  lines.push_back(long_line);
  draw_card(c.cr(), 1280, 720, "An extremely long title that would never fit on one line", lines,
            style);
  const int edge = static_cast<int>(0.03 * 720);
  for (int y = 0; y < 720; ++y) {
    for (int x = 0; x < 1280; ++x) {
      if (x >= edge && x < 1280 - edge && y >= edge && y < 720 - edge) continue;
      ASSERT_LE(luma(c.at(x, y)), 100) << x << "," << y;
    }
  }
}

TEST(Hud, CallerStateIsUnchanged) {
  Canvas c(1280, 720);
  c.fill(kSky);
  cairo_t* cr = c.cr();
  cairo_translate(cr, 10, 20);
  cairo_scale(cr, 0.5, 0.5);
  cairo_set_source_rgba(cr, 0.1, 0.2, 0.3, 0.4);
  cairo_set_line_width(cr, 7);
  cairo_set_operator(cr, CAIRO_OPERATOR_ADD);
  cairo_set_font_size(cr, 33);
  cairo_move_to(cr, 5, 6);
  cairo_line_to(cr, 50, 60);
  auto check = [&](const char* what) {
    EXPECT_EQ(cairo_status(cr), CAIRO_STATUS_SUCCESS) << what;
    cairo_matrix_t m;
    cairo_get_matrix(cr, &m);
    EXPECT_EQ(m.xx, 0.5) << what;
    EXPECT_EQ(m.yy, 0.5) << what;
    EXPECT_EQ(m.x0, 10) << what;
    EXPECT_EQ(m.y0, 20) << what;
    double r, g, b, a;
    ASSERT_EQ(cairo_pattern_get_rgba(cairo_get_source(cr), &r, &g, &b, &a), CAIRO_STATUS_SUCCESS);
    EXPECT_EQ(r, 0.1) << what;
    EXPECT_EQ(g, 0.2) << what;
    EXPECT_EQ(b, 0.3) << what;
    EXPECT_EQ(a, 0.4) << what;
    EXPECT_EQ(cairo_get_line_width(cr), 7) << what;
    EXPECT_EQ(cairo_get_operator(cr), CAIRO_OPERATOR_ADD) << what;
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    cairo_matrix_t fm;
    cairo_get_font_matrix(cr, &fm);
    EXPECT_EQ(fm.xx, 33) << what;
    double cx, cy;
    cairo_get_current_point(cr, &cx, &cy);
    EXPECT_EQ(cx, 50) << what;
    EXPECT_EQ(cy, 60) << what;
    cairo_path_t* path = cairo_copy_path(cr);
    EXPECT_EQ(path->num_data, 4) << what;  // move_to and line_to, two elements each
    cairo_path_destroy(path);
    double x0, y0, x1, y1;
    cairo_clip_extents(cr, &x0, &y0, &x1, &y1);
    EXPECT_EQ(x0, -20) << what;  // the whole surface: no clip left behind
    EXPECT_EQ(x1, (1280 - 10) * 2) << what;
  };
  HudState s = sample_state();
  s.outcome = "vultures win";
  draw_hud(cr, 640, 360, s, HudStyle{});
  check("draw_hud");
  draw_tile_label(cr, 640, 360, s, HudStyle{});
  check("draw_tile_label");
  draw_card(cr, 640, 360, "title", {"a", "b"}, HudStyle{});
  check("draw_card");
}

TEST(Hud, OddInputsDoNotCrash) {
  Canvas c(64, 48);
  c.fill(kSky);
  HudState s;
  s.game_time = std::nan("");
  s.game_length = -5;
  s.damage_done = std::nan("");
  s.survival = 7;
  s.alive = {-1, 1000000};
  s.units = {0, 0};
  s.member = "\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9";  // UTF-8 to cut
  s.outcome = "x";
  HudStyle style;
  style.font = "No Such Font Family";
  style.font_scale = std::nan("");
  style.panel_alpha = 3;
  draw_hud(c.cr(), 64, 48, s, style);
  draw_tile_label(c.cr(), 64, 48, s, style);
  draw_card(c.cr(), 64, 48, "", {}, style);
  draw_card(c.cr(), 64, 48, std::string(1000, 'x'), std::vector<std::string>(50, "y"), style);
  style.font.clear();
  draw_hud(c.cr(), 1, 1, s, style);
  draw_hud(c.cr(), 0, 10, s, style);
  draw_hud(c.cr(), -5, -5, s, style);
  draw_hud(nullptr, 64, 48, s, style);
  draw_tile_label(nullptr, 64, 48, s, style);
  draw_card(nullptr, 64, 48, "t", {}, style);
  EXPECT_EQ(cairo_status(c.cr()), CAIRO_STATUS_SUCCESS);
}

// cairo puts a context into a lasting error state on invalid UTF-8; the
// caller's frame must survive names read from any replay.
TEST(Hud, InvalidUtf8LeavesTheContextUsable) {
  Canvas c(1280, 720);
  c.fill(kSky);
  HudState s = sample_state();
  s.member = "bad \xFF\xFE bytes \xEF\xBF\xBE and a cut \xC3";
  s.side_names = {std::string("nul\0inside", 11), "\xED\xA0\x80 surrogate"};
  s.behaviour = "\xC0\xAF overlong";
  s.scenario.clear();
  for (int i = 0; i < 200; ++i) s.scenario += "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80";
  s.outcome = std::string(300, '\xE2');
  draw_hud(c.cr(), 1280, 720, s, HudStyle{});
  EXPECT_EQ(cairo_status(c.cr()), CAIRO_STATUS_SUCCESS);
  draw_tile_label(c.cr(), 640, 360, s, HudStyle{});
  EXPECT_EQ(cairo_status(c.cr()), CAIRO_STATUS_SUCCESS);
  draw_card(c.cr(), 1280, 720, s.member, {s.scenario, s.side_names[1], s.outcome}, HudStyle{});
  EXPECT_EQ(cairo_status(c.cr()), CAIRO_STATUS_SUCCESS);
  // The member line was still drawn, with the bad bytes replaced.
  Canvas d(1280, 720);
  d.fill(kSky);
  draw_hud(d.cr(), 1280, 720, s, HudStyle{});
  const HudLayout l = hud_layout(1280, 720, HudStyle{});
  int text = 0;
  for (int x = 0; x < 1280; ++x) {
    text += luma(d.at(x, static_cast<int>(l.footer.y + l.footer.h / 2))) > 200 ? 1 : 0;
  }
  EXPECT_GT(text, 0);
}

// Each side's row names its units, and a line under it its controller in a
// tint of the side's colour; without controllers the panel is as it was.
TEST(HudSides, UnitsAndControllerNameEachSide) {
  const HudStyle style;
  HudState s = sample_state();
  const HudLayout plain = hud_layout(1280, 720, style, s);
  EXPECT_EQ(plain.controller[0].w, 0);
  s.side_units = {"3 FVultures", "30 FZealots"};
  s.side_controllers = {"evolved member 83 (knee)", "baseline AI"};
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}, std::pair{426, 240}}) {
    const HudLayout l = hud_layout(w, h, style, s);
    EXPECT_GT(l.controller[0].w, 0);
    EXPECT_LT(l.controller[0].y + l.controller[0].h, l.controller[1].y + 1e-9);
    EXPECT_LT(l.controller[1].y + l.controller[1].h, l.damage_bar.y);
    EXPECT_LE(l.survival_bar.y + l.survival_bar.h, l.panel.y + l.panel.h);
    EXPECT_LT(l.panel.y + l.panel.h, l.banner.y);
    EXPECT_LT(l.banner.y + l.banner.h, l.footer.y);
  }
  const HudLayout l = hud_layout(1280, 720, style, s);
  Canvas with(1280, 720), without(1280, 720);
  with.fill(kSky);
  without.fill(kSky);
  draw_hud(with.cr(), 1280, 720, s, style);
  HudState none = s;
  none.side_controllers = {"", ""};
  draw_hud(without.cr(), 1280, 720, none, style);
  for (int side = 0; side < 2; ++side) {
    const HudRect& r = l.controller[side];
    const Rgb tint = mix(style.side_colours[side], style.text, 0.35);
    int tinted = 0;
    for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h); ++y)
      for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w); ++x)
        tinted += close_to(with.at(x, y), tint, 12) && !same(with.at(x, y), without.at(x, y));
    EXPECT_GT(tinted, 3 * l.font_px) << side;  // text, in the side's tint
  }
}

// A controller line too long for the panel widens it until the line fits
// whole at its size (it says who played), but never past 45% of the frame.
TEST(HudSides, ALongControllerWidensThePanelToFitWhole) {
  const HudStyle style;
  HudState s = sample_state();
  s.side_units = {"3 FVultures", "30 FZealots"};
  s.side_controllers = {"baseline AI", "baseline AI"};
  const double plain = hud_layout(1280, 720, style, s).panel.w;
  const std::string label = "evolved member 96 (most damage, knee, most survival)";
  s.side_controllers[0] = label;
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{960, 540}}) {
    const HudLayout l = hud_layout(w, h, style, s);
    EXPECT_GT(l.panel.w, plain * w / 1280 + 1) << w;
    EXPECT_LE(l.panel.x + l.panel.w, 0.45 * w + l.panel.x) << w;
    // The line's room, after the side's colour square and its gap (0.72 +
    // 0.5 font sizes), holds the label at the controller size (0.78).
    Canvas c(w, h);
    cairo_select_font_face(c.cr(), style.font.c_str(), CAIRO_FONT_SLANT_NORMAL,
                           CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(c.cr(), 0.78 * l.font_px);
    cairo_text_extents_t e;
    cairo_text_extents(c.cr(), label.c_str(), &e);
    EXPECT_LE(e.x_advance, l.controller[0].w - 1.22 * l.font_px) << w;
  }
  // One too long even for 45% of the frame stops there (and is cut).
  s.side_controllers[0] = std::string(400, 'm');
  const HudLayout capped = hud_layout(1280, 720, style, s);
  EXPECT_NEAR(capped.panel.w, 0.45 * 1280, 1e-6);
}

}  // namespace
}  // namespace micro3d::render

namespace micro3d::render {
namespace {

// The column of the timeline's middle row closest to `colour`, and how close.
std::pair<int, int> closest_column(Canvas& c, const HudRect& track, const Rgb& colour) {
  const int y = static_cast<int>(track.y + track.h / 2);
  int best = -1, best_error = 1 << 30;
  for (int x = static_cast<int>(track.x) - 2; x < static_cast<int>(track.x + track.w) + 2; ++x) {
    const Px p = c.at(x, y);
    const int e = std::abs(p.r - static_cast<int>(std::lround(colour.r * 255))) +
                  std::abs(p.g - static_cast<int>(std::lround(colour.g * 255))) +
                  std::abs(p.b - static_cast<int>(std::lround(colour.b * 255)));
    if (e < best_error) best_error = e, best = x;
  }
  return {best, best_error};
}

// Issue 25: a death puts a mark in its side's colour at its fraction of the
// skirmish, and the playhead is at the current time.
TEST(HudTimeline, ADeathIsMarkedAtItsFractionInItsSideColour) {
  const HudStyle style;
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}}) {
    for (const double f : {0.2, 0.65}) {
      HudState s = sample_state();
      s.timeline = true;
      s.game_time = 6;  // the playhead at 0.1 of 60 s
      s.deaths = {{f, 1}, {0.9, 0}};
      const HudLayout l = hud_layout(w, h, style, s);
      ASSERT_GT(l.timeline.w, 0);
      EXPECT_GT(l.timeline.y, l.panel.y + l.panel.h) << "under the panel";
      EXPECT_LT(l.timeline.y + l.timeline.h, l.banner.y);
      Canvas c(w, h);
      c.sky();
      draw_hud(c.cr(), w, h, s, style);
      const auto [opponent_x, opponent_error] =
          closest_column(c, l.timeline, style.side_colours[1]);
      EXPECT_LT(opponent_error, 30) << "an opponent-coloured mark";
      EXPECT_NEAR(opponent_x, l.timeline.x + f * l.timeline.w, 1.5) << w << "x" << h;
      const auto [player_x, player_error] = closest_column(c, l.timeline, style.side_colours[0]);
      EXPECT_LT(player_error, 30) << "a player-coloured mark";
      EXPECT_NEAR(player_x, l.timeline.x + 0.9 * l.timeline.w, 1.5);
      const auto [head_x, head_error] = closest_column(c, l.timeline, style.text);
      EXPECT_LT(head_error, 30) << "the playhead";
      EXPECT_NEAR(head_x, l.timeline.x + 0.1 * l.timeline.w, 2);
    }
  }
  // Without it the HUD is as before.
  HudState s = sample_state();
  EXPECT_EQ(hud_layout(1280, 720, style, s).timeline.w, 0);
  EXPECT_EQ(hud_layout(1280, 720, style, s).panel.h, hud_layout(1280, 720, style).panel.h);
}

// Slow motion is said in the time row, and nowhere else changes.
TEST(HudTimeline, SlowMotionIsShownInTheTimeRowOnly) {
  const HudStyle style;
  const int w = 1280, h = 720;
  HudState s = sample_state();
  Canvas plain(w, h), slow(w, h);
  plain.sky(), slow.sky();
  draw_hud(plain.cr(), w, h, s, style);
  s.relative_speed = 0.25;
  draw_hud(slow.cr(), w, h, s, style);
  const HudLayout l = hud_layout(w, h, style, s);
  // The time row: the text line just above the progress line.
  const int row_top = static_cast<int>(l.time_bar.y - 1.3 * l.font_px);
  const int row_bottom = static_cast<int>(l.time_bar.y);
  int inside = 0, outside = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (same(plain.at(x, y), slow.at(x, y))) continue;
      (y >= row_top && y < row_bottom ? inside : outside) += 1;
    }
  EXPECT_GT(inside, 50) << "the words are drawn";
  EXPECT_EQ(outside, 0);
}

}  // namespace
}  // namespace micro3d::render
