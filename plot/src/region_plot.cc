#include "actpoly/plot/region_plot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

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
  bounds.Extend(plot.com_path);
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
  // The CoM path, a step coloured by the sample it reaches.
  const std::array<double, 3> feasible_rgb = {0.05, 0.55, 0.15}, infeasible_rgb = {0.85, 0.1, 0.1};
  cairo_set_line_width(cr, 2.0);
  for (Eigen::Index c = 0; c < plot.com_path.cols(); ++c) {
    const std::array<double, 3>& rgb = plot.com_feasible[c] ? feasible_rgb : infeasible_rgb;
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    const double x = view.X(plot.com_path(0, c)), y = view.Y(plot.com_path(1, c));
    if (c > 0) {
      cairo_move_to(cr, view.X(plot.com_path(0, c - 1)), view.Y(plot.com_path(1, c - 1)));
      cairo_line_to(cr, x, y);
      cairo_stroke(cr);
    }
    cairo_arc(cr, x, y, 2.0, 0, 2 * M_PI);
    cairo_fill(cr);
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
    if (r.label.empty()) continue;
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
  const bool any_feasible =
      std::find(plot.com_feasible.begin(), plot.com_feasible.end(), true) != plot.com_feasible.end();
  const bool any_infeasible =
      std::find(plot.com_feasible.begin(), plot.com_feasible.end(), false) != plot.com_feasible.end();
  for (const auto& [shown, rgb, label] : {std::tuple{any_feasible, feasible_rgb, "CoM path, feasible"},
                                          std::tuple{any_infeasible, infeasible_rgb, "CoM path, infeasible"}}) {
    if (!shown) continue;
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, lx, ly - 4), cairo_line_to(cr, lx + 22, ly - 4);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    Text(cr, lx + 30, ly, label, 13);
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
  if (plot.regions.empty() && plot.feet.cols() == 0 && plot.com_path.cols() == 0) {
    throw std::invalid_argument("the plot has nothing to draw");
  }
  if (static_cast<Eigen::Index>(plot.com_feasible.size()) != plot.com_path.cols()) {
    throw std::invalid_argument("the CoM path needs a feasibility per point");
  }
  internal::WriteFigure(path, plot.width, plot.height, [&plot](cairo_t* cr) { Draw(cr, plot); });
}

}  // namespace actpoly
