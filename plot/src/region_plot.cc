#include "actpoly/plot/region_plot.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace actpoly {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/** Metres to device coordinates, equal scale on both axes. */
struct View {
  double x0, y0, scale, left, bottom;
  double X(double x) const { return left + (x - x0) * scale; }
  double Y(double y) const { return bottom - (y - y0) * scale; }
};

void Text(cairo_t* cr, double x, double y, const std::string& text, double size, double align_x = 0.0) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_move_to(cr, x - align_x * extents.width, y);
  cairo_show_text(cr, text.c_str());
}

void Draw(cairo_t* cr, const RegionPlot& plot) {
  const double W = plot.width, H = plot.height;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  // Bounds of everything drawn, with a margin.
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  auto extend = [&](const Eigen::Matrix2Xd& P) {
    for (Eigen::Index c = 0; c < P.cols(); ++c) {
      xmin = std::min(xmin, P(0, c)), xmax = std::max(xmax, P(0, c));
      ymin = std::min(ymin, P(1, c)), ymax = std::max(ymax, P(1, c));
    }
  };
  for (const PlotPolygon& r : plot.regions) extend(r.vertices);
  extend(plot.feet);
  if (plot.com) extend(*plot.com);
  const double pad = 0.12 * std::max({xmax - xmin, ymax - ymin, 0.1});
  xmin -= pad, xmax += pad, ymin -= pad, ymax += pad;
  const double left = 80, right = 30, top = 60, bottom = 70;
  const double scale = std::min((W - left - right) / (xmax - xmin), (H - top - bottom) / (ymax - ymin));
  const View view{xmin, ymin, scale, left, H - bottom};

  // Grid and ticks every 0.1 m (0.05 m when zoomed in).
  const double step = (xmax - xmin) < 0.6 ? 0.05 : 0.1;
  cairo_set_line_width(cr, 1.0);
  // One grid line with its tick label at t along an axis (vertical lines for x).
  auto grid_line = [&](double t, bool vertical) {
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, vertical ? view.X(t) : view.X(xmin), vertical ? view.Y(ymin) : view.Y(t));
    cairo_line_to(cr, vertical ? view.X(t) : view.X(xmax), vertical ? view.Y(ymax) : view.Y(t));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    char label[32];
    std::snprintf(label, sizeof label, "%.2f", std::abs(t) < 1e-9 ? 0.0 : t);
    if (vertical) {
      Text(cr, view.X(t), view.Y(ymin) + 18, label, 12, 0.5);
    } else {
      Text(cr, view.X(xmin) - 8, view.Y(t) + 4, label, 12, 1.0);
    }
  };
  for (double x = std::ceil(xmin / step) * step; x <= xmax; x += step) grid_line(x, true);
  for (double y = std::ceil(ymin / step) * step; y <= ymax; y += step) grid_line(y, false);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, view.X(xmin), view.Y(ymax), (xmax - xmin) * scale, (ymax - ymin) * scale);
  cairo_stroke(cr);
  Text(cr, view.X(0.5 * (xmin + xmax)), H - 25, "x [m]", 14, 0.5);
  cairo_save(cr);
  cairo_translate(cr, 28, view.Y(0.5 * (ymin + ymax)));
  cairo_rotate(cr, -M_PI / 2);
  Text(cr, 0, 0, "y [m]", 14, 0.5);
  cairo_restore(cr);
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
  double ly = view.Y(ymax) + 20;
  const double lx = view.X(xmin) + 12;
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

void DrawRegionPlot(const RegionPlot& plot, const std::string& path) {
  const bool png = EndsWith(path, ".png"), svg = EndsWith(path, ".svg");
  if (!png && !svg) throw std::invalid_argument("plot file '" + path + "' must end in .png or .svg");
  if (plot.regions.empty() && plot.feet.cols() == 0) throw std::invalid_argument("the plot has nothing to draw");
  if (plot.width < 100 || plot.height < 100) throw std::invalid_argument("the plot must be at least 100×100");
  cairo_surface_t* surface = png ? cairo_image_surface_create(CAIRO_FORMAT_ARGB32, plot.width, plot.height)
                                 : cairo_svg_surface_create(path.c_str(), plot.width, plot.height);
  cairo_t* cr = cairo_create(surface);
  Draw(cr, plot);
  cairo_destroy(cr);
  cairo_status_t status = png ? cairo_surface_write_to_png(surface, path.c_str()) : CAIRO_STATUS_SUCCESS;
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("could not write '" + path + "': " + cairo_status_to_string(status));
  }
}

}  // namespace actpoly
