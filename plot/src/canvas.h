#pragma once

#include <cairo-svg.h>
#include <cairo.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

/** @file What the figures of plot/ share: files, text, views and axes. */

namespace actpoly::internal {

inline bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/** Data to device coordinates, equal scale on both axes. */
struct View {
  double x0, y0, scale, left, bottom;
  double X(double x) const { return left + (x - x0) * scale; }
  double Y(double y) const { return bottom - (y - y0) * scale; }
};

/** Data bounds of a panel. */
struct Bounds {
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  void Extend(const Eigen::Matrix2Xd& P) {
    for (Eigen::Index c = 0; c < P.cols(); ++c) {
      xmin = std::min(xmin, P(0, c)), xmax = std::max(xmax, P(0, c));
      ymin = std::min(ymin, P(1, c)), ymax = std::max(ymax, P(1, c));
    }
  }
  /** Widens by `fraction` of the larger side (at least `minimum_side`). */
  void Pad(double fraction, double minimum_side) {
    const double pad = fraction * std::max({xmax - xmin, ymax - ymin, minimum_side});
    xmin -= pad, xmax += pad, ymin -= pad, ymax += pad;
  }
};

/** The view fitting `b` into the device box [left, right] × [top, bottom]. */
inline View Fit(const Bounds& b, double left, double right, double top, double bottom) {
  const double scale = std::min((right - left) / (b.xmax - b.xmin), (bottom - top) / (b.ymax - b.ymin));
  return View{b.xmin, b.ymin, scale, left, bottom};
}

inline void Text(cairo_t* cr, double x, double y, const std::string& text, double size, double align_x = 0.0) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_move_to(cr, x - align_x * extents.width, y);
  cairo_show_text(cr, text.c_str());
}

/** `text` cut at a character boundary and ended with "…" until it is at
 * most `width` wide at font size `size` (the whole text when it fits). */
inline std::string Elided(cairo_t* cr, std::string text, double size, double width) {
  cairo_set_font_size(cr, size);
  const auto fits = [&](const std::string& t) {
    cairo_text_extents_t extents;
    cairo_text_extents(cr, t.c_str(), &extents);
    return extents.x_advance <= width;
  };
  if (fits(text)) return text;
  while (!text.empty()) {  // one character at a time: its continuation bytes, then its first
    while (!text.empty() && (static_cast<unsigned char>(text.back()) & 0xC0) == 0x80) text.pop_back();
    if (!text.empty()) text.pop_back();
    if (fits(text + "…")) return text + "…";
  }
  return "";
}

/** A tick spacing of 1, 2 or 5 × 10^k giving about `count` ticks over
 * `span` (> 0), and the printf format that shows it ("%.2f" for 0.05). */
inline double NiceStep(double span, int count, char (&format)[16]) {
  const double raw = span / count, power = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = (raw / power < 1.5 ? 1.0 : raw / power < 3.5 ? 2.0 : raw / power < 7.5 ? 5.0 : 10.0) * power;
  const int decimals = std::clamp(-static_cast<int>(std::floor(std::log10(step) + 1e-9)), 0, 9);
  std::snprintf(format, sizeof format, "%%.%df", decimals);
  return step;
}

/** A grid every `step` with tick labels (format, e.g. "%.2f"), the frame,
 * and the axis labels, for the data box `b` in `view`. */
inline void Axes(cairo_t* cr, const View& view, const Bounds& b, double step, const char* format,
                 const std::string& x_label, const std::string& y_label) {
  cairo_set_line_width(cr, 1.0);
  auto grid_line = [&](double t, bool vertical) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, vertical ? view.X(t) : view.X(b.xmin), vertical ? view.Y(b.ymin) : view.Y(t));
    cairo_line_to(cr, vertical ? view.X(t) : view.X(b.xmax), vertical ? view.Y(b.ymax) : view.Y(t));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    char label[32];
    std::snprintf(label, sizeof label, format, std::abs(t) < 1e-9 * step ? 0.0 : t);
    if (vertical) {
      Text(cr, view.X(t), view.Y(b.ymin) + 18, label, 12, 0.5);
    } else {
      Text(cr, view.X(b.xmin) - 8, view.Y(t) + 4, label, 12, 1.0);
    }
  };
  for (double x = std::ceil(b.xmin / step) * step; x <= b.xmax; x += step) grid_line(x, true);
  for (double y = std::ceil(b.ymin / step) * step; y <= b.ymax; y += step) grid_line(y, false);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, view.X(b.xmin), view.Y(b.ymax), (b.xmax - b.xmin) * view.scale, (b.ymax - b.ymin) * view.scale);
  cairo_stroke(cr);
  Text(cr, view.X(0.5 * (b.xmin + b.xmax)), view.Y(b.ymin) + 42, x_label, 14, 0.5);
  cairo_save(cr);
  cairo_translate(cr, view.X(b.xmin) - 52, view.Y(0.5 * (b.ymin + b.ymax)));
  cairo_rotate(cr, -M_PI / 2);
  Text(cr, 0, 0, y_label, 14, 0.5);
  cairo_restore(cr);
}

/** A PNG or SVG (by the extension) of width × height, drawn by draw(cr) on a
 * white background.
 * @throws std::invalid_argument for another extension or a size below
 * 100 × 100, or when the file cannot be written (naming it and why). */
template <typename Draw>
void WriteFigure(const std::string& path, int width, int height, Draw&& draw) {
  const bool png = EndsWith(path, ".png"), svg = EndsWith(path, ".svg");
  if (!png && !svg) throw std::invalid_argument("plot file '" + path + "' must end in .png or .svg");
  if (width < 100 || height < 100) throw std::invalid_argument("the plot must be at least 100×100");
  cairo_surface_t* surface = png ? cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height)
                                 : cairo_svg_surface_create(path.c_str(), width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  draw(cr);
  cairo_destroy(cr);
  cairo_status_t status = png ? cairo_surface_write_to_png(surface, path.c_str()) : CAIRO_STATUS_SUCCESS;
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::invalid_argument("could not write '" + path + "': " + cairo_status_to_string(status));
  }
}

}  // namespace actpoly::internal
