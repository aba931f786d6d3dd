#include "report/cairo_support.hpp"

#include <cairo-svg.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "report/html_text.hpp"

namespace micro3d::report {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check_cairo(cairo_status_t status, const std::string& path) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot draw the figure: " + cairo_status_to_string(status));
}

std::string render_svg(const std::string& title, const std::string& path, int width, int height,
                       const std::function<void(cairo_t*)>& draw) {
  std::string svg;
  SurfacePtr surface(cairo_svg_surface_create_for_stream(append_to_string, &svg, width, height));
  // Pixels, so the SVG and a PNG of the same size show at the same size.
  cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
  {
    CairoPtr cr(cairo_create(surface.get()));
    draw(cr.get());
    check_cairo(cairo_status(cr.get()), path);
  }
  cairo_surface_finish(surface.get());
  check_cairo(cairo_surface_status(surface.get()), path);
  // Cairo draws text as glyph outlines; a <title> keeps the figure's title
  // findable and readable by screen readers and search.
  if (!title.empty()) {
    const std::size_t open = svg.find("<svg");
    const std::size_t end = open == std::string::npos ? open : svg.find('>', open);
    if (end != std::string::npos)
      svg.insert(end + 1, "\n<title>" + html_escape(title) + "</title>");
  }
  return svg;
}

std::string render_png(const std::string& path, int width, int height,
                       const std::function<void(cairo_t*)>& draw) {
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  check_cairo(cairo_surface_status(surface.get()), path);
  {
    CairoPtr cr(cairo_create(surface.get()));
    draw(cr.get());
    check_cairo(cairo_status(cr.get()), path);
  }
  cairo_surface_flush(surface.get());
  std::string png;
  check_cairo(cairo_surface_write_to_png_stream(surface.get(), append_to_string, &png), path);
  return png;
}

}  // namespace

std::string render_with_cairo(FigureFormat format, int width, int height, const std::string& title,
                              const std::string& path, const std::function<void(cairo_t*)>& draw) {
  return format == FigureFormat::kSvg ? render_svg(title, path, width, height, draw)
                                      : render_png(path, width, height, draw);
}

Ticks nice_ticks(double lo, double hi) {
  const double raw = (hi - lo) / 5;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  const double step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * magnitude;
  Ticks t;
  t.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  const double eps = step * 1e-9;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1) {
    const double v = k * step;
    t.values.push_back(std::fabs(v) < eps ? 0.0 : v);  // no "-0.0"
  }
  return t;
}

std::string tick_label(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

void set_font(cairo_t* cr, double size) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

double digit_height(cairo_t* cr) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, "0", &e);
  return -e.y_bearing;
}

void show_text_at(cairo_t* cr, const std::string& text, double x, double baseline) {
  cairo_move_to(cr, x, baseline);
  cairo_show_text(cr, text.c_str());
}

}  // namespace micro3d::report
