#include "report/gallery_svg.hpp"

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "report/cairo_support.hpp"
#include "report/html_text.hpp"

namespace micro3d::report {
namespace {

constexpr double kMarkerRadius = 4.2, kMemberRadius = 9.5;
constexpr double kTickLength = 5;

std::string num(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f", v);
  return std::string(s) == "-0.0" ? "0.0" : s;
}

std::string three(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", v);
  return s;
}

bool finite(const std::pair<double, double>& p) {
  return std::isfinite(p.first) && std::isfinite(p.second);
}

bool in_range(const Figure& f, const std::pair<double, double>& p) {
  return finite(p) && p.first >= f.x_min && p.first <= f.x_max && p.second >= f.y_min &&
         p.second <= f.y_max;
}

bool has_line(Series::Style s) {
  return s == Series::kLine || s == Series::kPointsAndLine;
}
bool has_markers(Series::Style s) {
  return s != Series::kLine;
}

Rgb darker(const Rgb& c) {
  return {c.r * 0.6, c.g * 0.6, c.b * 0.6};
}

// The cairo figures' markers (figure.cpp: circle, square, triangle,
// diamond, cross by series index), of about equal area.
std::string marker(int index, double x, double y, double r, const Rgb& colour) {
  const std::string fill = std::string(" fill=\"") + css_colour(colour) + "\" stroke=\"" +
                           css_colour(darker(colour)) + "\" stroke-width=\"0.8\"/>";
  switch (index % 5) {
    case 0:
      return std::string("<circle cx=\"") + num(x) + "\" cy=\"" + num(y) + "\" r=\"" + num(r) +
             "\"" + fill;
    case 1: {
      const double h = r * 0.89;
      return std::string("<rect x=\"") + num(x - h) + "\" y=\"" + num(y - h) + "\" width=\"" +
             num(2 * h) + "\" height=\"" + num(2 * h) + "\"" + fill;
    }
    case 2: {
      const double R = r * 1.35;
      return std::string("<path d=\"M") + num(x) + " " + num(y - R) + "L" + num(x + R * 0.866) +
             " " + num(y + R * 0.5) + "L" + num(x - R * 0.866) + " " + num(y + R * 0.5) + "Z\"" +
             fill;
    }
    case 3: {
      const double R = r * 1.25;
      return std::string("<path d=\"M") + num(x) + " " + num(y - R) + "L" + num(x + R) + " " +
             num(y) + "L" + num(x) + " " + num(y + R) + "L" + num(x - R) + " " + num(y) + "Z\"" +
             fill;
    }
    default: {
      const double a = r * 1.05;
      return std::string("<path d=\"M") + num(x - a) + " " + num(y - a) + "L" + num(x + a) + " " +
             num(y + a) + "M" + num(x - a) + " " + num(y + a) + "L" + num(x + a) + " " +
             num(y - a) + "\" stroke=\"" + css_colour(colour) +
             "\" stroke-width=\"2\" stroke-linecap=\"round\"/>";
    }
  }
}

std::string line_path(const Figure& f, const PlotArea& a, const Series& s, const Rgb& colour) {
  std::string d;
  bool pen = false;
  for (const auto& p : s.points) {
    if (!finite(p)) {
      pen = false;
      continue;
    }
    d += pen ? 'L' : 'M';
    d += num(a.x_px(f, p.first)) + " " + num(a.y_px(f, p.second));
    pen = true;
  }
  if (d.empty()) return "";
  return "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + css_colour(colour) +
         "\" stroke-width=\"1.6\" stroke-linejoin=\"round\" stroke-linecap=\"round\"/>";
}

std::string error_bars(const Figure& f, const PlotArea& a, const Series& s, const Rgb& colour) {
  std::string d;
  const double cap = 3;
  for (std::size_t i = 0; i < s.points.size() && i < s.errors.size(); ++i) {
    const auto& p = s.points[i];
    if (!in_range(f, p)) continue;
    const double x = a.x_px(f, p.first), y = a.y_px(f, p.second);
    const double ex = std::fabs(s.errors[i].first), ey = std::fabs(s.errors[i].second);
    if (ex > 0 && std::isfinite(ex)) {
      const double x0 = a.x_px(f, p.first - ex), x1 = a.x_px(f, p.first + ex);
      d += std::string("M") + num(x0) + " " + num(y) + "H" + num(x1) + "M" + num(x0) + " " +
           num(y - cap) + "V" + num(y + cap) + "M" + num(x1) + " " + num(y - cap) + "V" +
           num(y + cap);
    }
    if (ey > 0 && std::isfinite(ey)) {
      const double y0 = a.y_px(f, p.second - ey), y1 = a.y_px(f, p.second + ey);
      d += std::string("M") + num(x) + " " + num(y0) + "V" + num(y1) + "M" + num(x - cap) + " " +
           num(y0) + "H" + num(x + cap) + "M" + num(x - cap) + " " + num(y1) + "H" + num(x + cap);
    }
  }
  if (d.empty()) return "";
  return "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + css_colour(colour) +
         "\" stroke-width=\"1.2\"/>";
}

std::string axes(const Figure& f, const PlotArea& a) {
  const Ticks xt = nice_ticks(f.x_min, f.x_max), yt = nice_ticks(f.y_min, f.y_max);
  std::string grid, ticks, labels;
  for (double v : xt.values) {
    const std::string x = num(a.x_px(f, v));
    grid += "M" + x + " " + num(a.top) + "V" + num(a.bottom);
    ticks += "M" + x + " " + num(a.bottom) + "v" + num(kTickLength);
    labels += "<text x=\"" + x + "\" y=\"" + num(a.bottom + kTickLength + 15) +
              "\" text-anchor=\"middle\">" + tick_label(v, xt.decimals) + "</text>";
  }
  for (double v : yt.values) {
    const std::string y = num(a.y_px(f, v));
    grid += std::string("M") + num(a.left) + " " + y + "H" + num(a.right);
    ticks += std::string("M") + num(a.left) + " " + y + "h" + num(-kTickLength);
    labels += std::string("<text x=\"") + num(a.left - kTickLength - 4) + "\" y=\"" + y +
              "\" dy=\"0.35em\" text-anchor=\"end\">" + tick_label(v, yt.decimals) + "</text>";
  }
  std::string out = "<path class=\"grid\" d=\"" + grid + "\"/>";
  out += std::string("<rect class=\"frame\" x=\"") + num(a.left) + "\" y=\"" + num(a.top) +
         "\" width=\"" + num(a.right - a.left) + "\" height=\"" + num(a.bottom - a.top) + "\"/>";
  out += "<path class=\"frame\" d=\"" + ticks + "\"/>";
  out += "<g class=\"tick-labels\">" + labels + "</g>";
  const double mid_x = (a.left + a.right) / 2, mid_y = (a.top + a.bottom) / 2;
  if (!f.x_label.empty())
    out += std::string("<text class=\"axis-label\" x=\"") + num(mid_x) + "\" y=\"" +
           num(a.bottom + kTickLength + 38) + "\" text-anchor=\"middle\">" +
           html_escape(f.x_label) + "</text>";
  if (!f.y_label.empty())
    out += std::string("<text class=\"axis-label\" transform=\"translate(") + num(a.left - 44) +
           " " + num(mid_y) + ") rotate(-90)\" text-anchor=\"middle\">" + html_escape(f.y_label) +
           "</text>";
  return out;
}

// Where each member's marker goes: on its point, unless an earlier marker
// is there already (members with equal or close objectives, common when a
// co-evolution's champions repeat); then beside it, on the first free place
// of a ring around the point, joined to it by a line, so every marker stays
// visible and clickable. Deterministic: members in their order.
std::vector<std::pair<double, double>> marker_places(const Figure& f, const PlotArea& a,
                                                     const std::vector<const GalleryMember*>& ms) {
  constexpr double kPi = 3.14159265358979323846;
  const double clear = 2 * kMemberRadius + 1;
  std::vector<std::pair<double, double>> placed;
  auto free_at = [&](double x, double y) {
    for (const auto& [px, py] : placed)
      if (std::hypot(px - x, py - y) < clear) return false;
    return x >= a.left && x <= a.right && y >= a.top && y <= a.bottom;
  };
  for (const GalleryMember* m : ms) {
    const double x = a.x_px(f, m->damage_done), y = a.y_px(f, m->survival);
    std::pair<double, double> at{x, y};
    if (!free_at(x, y)) {
      bool found = false;
      for (int ring = 1; ring <= 4 && !found; ++ring)
        for (int k = 0; k < 8 && !found; ++k) {
          const double angle = -kPi / 4 + k * kPi / 4, d = ring * clear;
          const double cx = x + d * std::cos(angle), cy = y - d * std::sin(angle);
          if (free_at(cx, cy)) at = {cx, cy}, found = true;
        }
    }
    placed.push_back(at);
  }
  return placed;
}

std::string member_link(const GalleryMember& m, int number, std::pair<double, double> at,
                        const Rgb side_colours[2]) {
  const auto [x, y] = at;
  const std::string name = m.title + ": damage done " + three(m.damage_done) + ", survival " +
                           three(m.survival) + " (" + m.side + ")";
  const Rgb& c = side_colours[m.side_index == 0 ? 0 : 1];
  std::string out = std::string("<a class=\"member\" href=\"#") + html_escape(m.key) +
                    "\" data-member=\"" + html_escape(m.key) + "\" aria-label=\"" +
                    html_escape(name) + "\">";
  out += std::string("<title>") + html_escape(name) + "</title>";
  out += std::string("<circle class=\"ring\" cx=\"") + num(x) + "\" cy=\"" + num(y) + "\" r=\"" +
         num(kMemberRadius + 4) + "\"/>";
  out += std::string("<circle class=\"dot\" cx=\"") + num(x) + "\" cy=\"" + num(y) + "\" r=\"" +
         num(kMemberRadius) + "\" fill=\"" + css_colour(c) + "\"/>";
  out += std::string("<text x=\"") + num(x) + "\" y=\"" + num(y) +
         "\" dy=\"0.35em\" text-anchor=\"middle\">" + std::to_string(number) + "</text></a>";
  return out;
}

}  // namespace

std::string css_colour(const Rgb& c) {
  auto byte = [](double v) {
    return static_cast<int>(std::lround(std::fmin(1.0, std::fmax(0.0, v)) * 255));
  };
  char s[8];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return s;
}

std::string gallery_svg(const GalleryFigure& gf, const std::vector<const GalleryMember*>& members,
                        const Rgb side_colours[2]) {
  const Figure& f = gf.figure;
  const PlotArea a = plot_area(kGallerySvgWidth, kGallerySvgHeight);
  const std::string clip = gf.id + "-clip";
  std::string out = std::string("<svg class=\"plot\" viewBox=\"0 0 ") +
                    std::to_string(kGallerySvgWidth) + " " + std::to_string(kGallerySvgHeight) +
                    "\" role=\"group\" aria-labelledby=\"" + html_escape(gf.id) + "-caption\">";
  out += std::string("<defs><clipPath id=\"") + html_escape(clip) + "\"><rect x=\"" + num(a.left) +
         "\" y=\"" + num(a.top) + "\" width=\"" + num(a.right - a.left) + "\" height=\"" +
         num(a.bottom - a.top) + "\"/></clipPath></defs>";
  out += "<g aria-hidden=\"true\">" + axes(f, a);
  out += std::string("<g clip-path=\"url(#") + html_escape(clip) + ")\">";
  for (int i = 0; i < static_cast<int>(f.series.size()); ++i) {
    const Series& s = f.series[i];
    const Rgb colour = s.colour.value_or(palette_colour(i));
    if (has_line(s.style)) out += line_path(f, a, s, colour);
    if (s.style == Series::kErrorBars) out += error_bars(f, a, s, colour);
    if (has_markers(s.style))
      for (const auto& p : s.points)
        if (in_range(f, p))
          out += marker(i, a.x_px(f, p.first), a.y_px(f, p.second), kMarkerRadius, colour);
  }
  out += "</g></g><g class=\"members\">";
  const std::vector<std::pair<double, double>> places = marker_places(f, a, members);
  // A moved marker's leader to its true point, under every marker (a
  // leader over an earlier marker would take its clicks).
  out += "<g class=\"leaders\" aria-hidden=\"true\">";
  for (std::size_t k = 0; k < members.size(); ++k) {
    const double px = a.x_px(f, members[k]->damage_done), py = a.y_px(f, members[k]->survival);
    const auto [x, y] = places[k];
    if (x != px || y != py)
      out += std::string("<path class=\"leader\" d=\"M") + num(px) + " " + num(py) + "L" + num(x) +
             " " + num(y) + "\"/><circle class=\"spot\" cx=\"" + num(px) + "\" cy=\"" + num(py) +
             "\" r=\"2.5\"/>";
  }
  out += "</g>";
  for (std::size_t k = 0; k < members.size(); ++k)
    out += member_link(*members[k], static_cast<int>(k) + 1, places[k], side_colours);
  out += "</g></svg>";
  return out;
}

std::string series_swatch_svg(const Series& s, int index, const Rgb& colour) {
  std::string out =
      "<svg class=\"swatch\" viewBox=\"0 0 30 14\" width=\"30\" height=\"14\" "
      "aria-hidden=\"true\">";
  if (has_line(s.style))
    out += std::string("<path d=\"M1 7H29\" stroke=\"") + css_colour(colour) +
           "\" stroke-width=\"1.6\"/>";
  if (s.style == Series::kErrorBars)
    out += std::string("<path d=\"M15 1V13M12 1H18M12 13H18\" fill=\"none\" stroke=\"") +
           css_colour(colour) + "\" stroke-width=\"1.2\"/>";
  if (has_markers(s.style)) out += marker(index, 15, 7, kMarkerRadius, colour);
  return out + "</svg>";
}

}  // namespace micro3d::report
