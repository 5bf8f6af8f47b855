#include "actpoly/plot/heat_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "canvas.h"

namespace actpoly {
namespace {

using internal::Text;

// A perceptually ordered scale (close to matplotlib's viridis) at u ∈ [0, 1].
std::array<double, 3> Colour(double u) {
  static constexpr std::array<std::array<double, 3>, 5> kStops = {
      {{0.27, 0.00, 0.33}, {0.23, 0.32, 0.55}, {0.13, 0.57, 0.55}, {0.37, 0.79, 0.38}, {0.99, 0.91, 0.14}}};
  const double s = std::clamp(u, 0.0, 1.0) * (kStops.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(s), kStops.size() - 2);
  const double f = s - static_cast<double>(i);
  std::array<double, 3> rgb;
  for (int k = 0; k < 3; ++k) rgb[k] = (1 - f) * kStops[i][k] + f * kStops[i + 1][k];
  return rgb;
}

void Draw(cairo_t* cr, const HeatMap& map, double lo, double hi) {
  const Eigen::Index nx = map.x.size(), ny = map.y.size();
  const double dx = (map.x[nx - 1] - map.x[0]) / static_cast<double>(nx - 1);
  const double dy = (map.y[ny - 1] - map.y[0]) / static_cast<double>(ny - 1);
  internal::Bounds bounds{map.x[0] - dx / 2, map.x[nx - 1] + dx / 2, map.y[0] - dy / 2, map.y[ny - 1] + dy / 2};
  const internal::View view = internal::Fit(bounds, 80, map.width - 150, 60, map.height - 70);
  Text(cr, map.width / 2.0, 35, map.title, 18, 0.5);
  // The cells; NaN grey.
  for (Eigen::Index r = 0; r < ny; ++r) {
    for (Eigen::Index c = 0; c < nx; ++c) {
      const double v = map.values(r, c);
      const std::array<double, 3> rgb =
          std::isnan(v) ? std::array<double, 3>{0.88, 0.88, 0.88} : Colour((v - lo) / (hi - lo));
      cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
      cairo_rectangle(cr, view.X(map.x[c] - dx / 2), view.Y(map.y[r] + dy / 2), dx * view.scale + 0.5,
                      dy * view.scale + 0.5);
      cairo_fill(cr);
    }
  }
  // Where values begin: the edges between a cell with one and one without
  // (not the grid's own edge).
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  const auto defined = [&](Eigen::Index r, Eigen::Index c) {
    return r < 0 || r >= ny || c < 0 || c >= nx || !std::isnan(map.values(r, c));
  };
  for (Eigen::Index r = 0; r < ny; ++r) {
    for (Eigen::Index c = 0; c < nx; ++c) {
      if (std::isnan(map.values(r, c))) continue;
      const double x0 = map.x[c] - dx / 2, x1 = map.x[c] + dx / 2, y0 = map.y[r] - dy / 2, y1 = map.y[r] + dy / 2;
      const auto edge = [&](double ax, double ay, double bx, double by) {
        cairo_move_to(cr, view.X(ax), view.Y(ay));
        cairo_line_to(cr, view.X(bx), view.Y(by));
      };
      if (!defined(r, c - 1)) edge(x0, y0, x0, y1);
      if (!defined(r, c + 1)) edge(x1, y0, x1, y1);
      if (!defined(r - 1, c)) edge(x0, y0, x1, y0);
      if (!defined(r + 1, c)) edge(x0, y1, x1, y1);
    }
  }
  cairo_stroke(cr);
  char format[16], label[32];
  const double step = internal::NiceStep(bounds.xmax - bounds.xmin, 6, format);
  internal::Axes(cr, view, bounds, step, format, map.x_label, map.y_label);
  if (map.marker) {
    const double x = view.X(map.marker->x()), y = view.Y(map.marker->y());
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_new_path(cr);
    cairo_arc(cr, x, y, 6, 0, 2 * M_PI);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 2);
    cairo_stroke(cr);
    Text(cr, x + 10, y - 8, map.marker_label, 13);
  }
  // The colour bar, its ends and a middle value labelled.
  const double bar_left = map.width - 120, top = 60, bottom = map.height - 70;
  for (int i = 0; i < 200; ++i) {
    const std::array<double, 3> rgb = Colour(i / 199.0);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    const double y = bottom - (bottom - top) * (i + 1) / 200.0;
    cairo_rectangle(cr, bar_left, y, 20, (bottom - top) / 200.0 + 0.5);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  for (const double u : {0.0, 0.5, 1.0}) {
    const double value = lo + u * (hi - lo);
    std::snprintf(label, sizeof label, "%.3g", std::abs(value) < 1e-9 * (hi - lo) ? 0.0 : value);
    Text(cr, bar_left + 26, bottom - u * (bottom - top) + 4, label, 12);
  }
  cairo_save(cr);
  cairo_translate(cr, bar_left - 8, (top + bottom) / 2);
  cairo_rotate(cr, -M_PI / 2);
  Text(cr, 0, 0, map.value_label, 13, 0.5);
  cairo_restore(cr);
}

}  // namespace

void DrawHeatMap(const HeatMap& map, const std::string& path) {
  if (map.x.size() < 2 || map.y.size() < 2) throw std::invalid_argument("the heat map needs at least 2 × 2 cells");
  if (map.values.rows() != map.y.size() || map.values.cols() != map.x.size()) {
    throw std::invalid_argument("the heat map's values must be " + std::to_string(map.y.size()) + " × " +
                                std::to_string(map.x.size()) + " (y by x)");
  }
  double lo = INFINITY, hi = -INFINITY;
  for (Eigen::Index i = 0; i < map.values.size(); ++i) {
    const double v = map.values.data()[i];
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(lo <= hi)) throw std::invalid_argument("the heat map has no finite value");
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) hi = lo + 1.0;
  internal::WriteFigure(path, map.width, map.height, [&](cairo_t* cr) { Draw(cr, map, lo, hi); });
}

}  // namespace actpoly
