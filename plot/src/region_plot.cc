#include "actpoly/plot/region_plot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "canvas.h"

namespace actpoly {
namespace {

using internal::Bounds;
using internal::Text;

void Draw(cairo_t* cr, const RegionPlot& plot) {
  const double W = plot.width, H = plot.height;
  // Bounds of everything drawn, with a margin.
  Bounds bounds;
  for (const PlotPolygon& r : plot.regions) bounds.Extend(r.vertices);
  bounds.Extend(plot.feet);
  if (plot.com) bounds.Extend(*plot.com);
  bounds.Pad(0.12, 0.1);
  const internal::View view = internal::Fit(bounds, 80, W - 30, 60, H - 70);
  // Grid and ticks every 0.1 m (0.05 m when zoomed in).
  internal::Axes(cr, view, bounds, (bounds.xmax - bounds.xmin) < 0.6 ? 0.05 : 0.1, "%.2f", "x [m]", "y [m]");
  Text(cr, W / 2, 35, plot.title, 18, 0.5);

  // Regions, translucent, with their edges.
  for (const PlotPolygon& r : plot.regions) {
    if (r.vertices.cols() == 0) continue;
    cairo_new_path(cr);
    for (Eigen::Index c = 0; c < r.vertices.cols(); ++c) {
      cairo_line_to(cr, view.X(r.vertices(0, c)), view.Y(r.vertices(1, c)));
    }
    cairo_close_path(cr);
    cairo_set_source_rgba(cr, r.rgb[0], r.rgb[1], r.rgb[2], 0.18);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, r.rgb[0], r.rgb[1], r.rgb[2]);
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
  }
  // Feet and the CoM.
  for (Eigen::Index c = 0; c < plot.feet.cols(); ++c) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_arc(cr, view.X(plot.feet(0, c)), view.Y(plot.feet(1, c)), 5, 0, 2 * M_PI);
    cairo_fill(cr);
    if (c < static_cast<Eigen::Index>(plot.foot_names.size())) {
      Text(cr, view.X(plot.feet(0, c)) + 8, view.Y(plot.feet(1, c)) - 8, plot.foot_names[c], 13);
    }
  }
  if (plot.com) {
    const double x = view.X(plot.com->x()), y = view.Y(plot.com->y());
    cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, x - 8, y - 8), cairo_line_to(cr, x + 8, y + 8);
    cairo_move_to(cr, x - 8, y + 8), cairo_line_to(cr, x + 8, y - 8);
    cairo_stroke(cr);
    Text(cr, x + 10, y + 18, plot.com_label, 13);
  }
  // Legend.
  double ly = view.Y(bounds.ymax) + 20;
  const double lx = view.X(bounds.xmin) + 12;
  for (const PlotPolygon& r : plot.regions) {
    cairo_set_source_rgba(cr, r.rgb[0], r.rgb[1], r.rgb[2], 0.35);
    cairo_rectangle(cr, lx, ly - 10, 22, 12);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, r.rgb[0], r.rgb[1], r.rgb[2]);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    Text(cr, lx + 30, ly, r.label, 13);
    ly += 20;
  }
}

}  // namespace

std::array<double, 3> RegionColour(std::string_view kind) {
  if (kind == "support") return {0.1, 0.45, 0.85};
  if (kind == "actuation") return {0.55, 0.55, 0.55};
  if (kind == "feasible") return {0.1, 0.65, 0.2};
  return PlotPolygon{}.rgb;
}

void DrawRegionPlot(const RegionPlot& plot, const std::string& path) {
  if (plot.regions.empty() && plot.feet.cols() == 0) throw std::invalid_argument("the plot has nothing to draw");
  internal::WriteFigure(path, plot.width, plot.height, [&plot](cairo_t* cr) { Draw(cr, plot); });
}

}  // namespace actpoly
