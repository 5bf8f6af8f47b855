#include "actpoly/plot/force_polytope_plot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "canvas.h"

namespace actpoly {
namespace {

using internal::Bounds;
using internal::Text;

// A grid step of 1, 2 or 5 × 10^k giving about five lines over `span`.
double NiceStep(double span) {
  const double raw = span / 5.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw) return m * decade;
  }
  return 10.0 * decade;
}

// One panel: the polytope and cone under the 2 × 3 `projection`, in the
// device box [left, right] × [top, bottom].
void Panel(cairo_t* cr, const ForcePolytopePlot& plot, const Eigen::Matrix<double, 2, 3>& projection, double left,
           double right, double top, double bottom, const std::string& caption, const std::string& x_label,
           const std::string& y_label, bool grid) {
  const Eigen::Matrix2Xd points = projection * plot.vertices;
  const double extent = plot.vertices.cwiseAbs().maxCoeff();
  const Eigen::Matrix2Xd cone = projection * (extent * plot.cone_edges);
  Bounds bounds;
  bounds.Extend(points);
  bounds.Extend(cone);
  bounds.Extend(Eigen::Vector2d::Zero());
  bounds.Pad(0.08, 1e-9 + extent);
  const internal::View view = internal::Fit(bounds, left, right, top, bottom);
  if (grid) internal::Axes(cr, view, bounds, NiceStep(std::max(bounds.xmax - bounds.xmin, bounds.ymax - bounds.ymin)),
                           "%.0f", x_label, y_label);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  Text(cr, 0.5 * (left + right), top - 12, caption, 14, 0.5);

  // Facets, their vertices in angular order about the projected centroid
  // (a convex polygon projects to a convex polygon, or to a segment).
  for (const std::vector<int>& facet : plot.facets) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const int v : facet) centre += points.col(v);
    centre /= static_cast<double>(facet.size());
    std::vector<int> order = facet;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const Eigen::Vector2d da = points.col(a) - centre, db = points.col(b) - centre;
      return std::atan2(da.y(), da.x()) < std::atan2(db.y(), db.x());
    });
    cairo_new_path(cr);
    for (const int v : order) cairo_line_to(cr, view.X(points(0, v)), view.Y(points(1, v)));
    cairo_close_path(cr);
    cairo_set_source_rgba(cr, 0.1, 0.65, 0.2, 0.10);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, 0.05, 0.35, 0.1, 0.8);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
  // The cone's edges from the origin.
  cairo_set_source_rgb(cr, 0.1, 0.45, 0.85);
  cairo_set_line_width(cr, 1.5);
  for (Eigen::Index j = 0; j < cone.cols(); ++j) {
    cairo_move_to(cr, view.X(0.0), view.Y(0.0));
    cairo_line_to(cr, view.X(cone(0, j)), view.Y(cone(1, j)));
  }
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_arc(cr, view.X(0.0), view.Y(0.0), 3, 0, 2 * M_PI);
  cairo_fill(cr);
}

}  // namespace

void DrawForcePolytopePlot(const ForcePolytopePlot& plot, const std::string& path) {
  if (plot.vertices.cols() == 0) throw std::invalid_argument("the force polytope plot has no vertices");
  for (const std::vector<int>& facet : plot.facets) {
    for (const int v : facet) {
      if (v < 0 || v >= plot.vertices.cols()) {
        throw std::invalid_argument("facet vertex " + std::to_string(v) + " is not a vertex (there are " +
                                    std::to_string(plot.vertices.cols()) + ")");
      }
    }
  }
  internal::WriteFigure(path, plot.width, plot.height, [&plot](cairo_t* cr) {
    const double W = plot.width, H = plot.height, w = W / 3.0;
    Text(cr, W / 2, 28, plot.title, 18, 0.5);
    // An oblique view (azimuth −60°, elevation 25°) and the two side views.
    const double az = -M_PI / 3, el = 25.0 * M_PI / 180.0;
    Eigen::Matrix<double, 2, 3> oblique, xz, yz;
    oblique << std::cos(az), -std::sin(az), 0.0,  //
        std::sin(az) * std::sin(el), std::cos(az) * std::sin(el), std::cos(el);
    xz << 1, 0, 0, 0, 0, 1;
    yz << 0, 1, 0, 0, 0, 1;
    Panel(cr, plot, oblique, 20, w - 20, 70, H - 30, "3-D view (green: F, blue: friction cone)", "", "", false);
    Panel(cr, plot, xz, w + 70, 2 * w - 15, 70, H - 60, "projection on xz", "fx [N]", "fz [N]", true);
    Panel(cr, plot, yz, 2 * w + 70, W - 15, 70, H - 60, "projection on yz", "fy [N]", "fz [N]", true);
  });
}

}  // namespace actpoly
