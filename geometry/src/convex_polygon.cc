#include "actpoly/geometry/convex_polygon.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace actpoly {

ConvexPolygon OrderConvexPolygon(const Eigen::Matrix2Xd& points, double tol) {
  ConvexPolygon polygon;
  std::vector<Eigen::Vector2d> p;
  for (Eigen::Index c = 0; c < points.cols(); ++c) {
    bool repeated = false;
    for (const Eigen::Vector2d& q : p) repeated = repeated || (q - points.col(c)).norm() <= tol;
    if (!repeated) p.push_back(points.col(c));
  }
  if (p.size() > 2) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& q : p) centre += q;
    centre /= static_cast<double>(p.size());
    std::sort(p.begin(), p.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return std::atan2(a.y() - centre.y(), a.x() - centre.x()) < std::atan2(b.y() - centre.y(), b.x() - centre.x());
    });
    // Drop a point within tol of the segment joining its neighbours.
    for (bool changed = true; changed && p.size() > 2;) {
      changed = false;
      for (size_t i = 0; i < p.size() && p.size() > 2; ++i) {
        const Eigen::Vector2d& a = p[(i + p.size() - 1) % p.size()];
        const Eigen::Vector2d& c = p[(i + 1) % p.size()];
        const Eigen::Vector2d edge = c - a;
        const double off = std::abs(edge.x() * (p[i].y() - a.y()) - edge.y() * (p[i].x() - a.x())) /
                           std::max(edge.norm(), 1e-300);
        if (off <= tol) {
          p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
          changed = true;
          break;
        }
      }
    }
  }
  polygon.vertices.resize(2, static_cast<Eigen::Index>(p.size()));
  for (size_t i = 0; i < p.size(); ++i) polygon.vertices.col(static_cast<Eigen::Index>(i)) = p[i];
  for (size_t i = 0; p.size() > 2 && i < p.size(); ++i) {
    const Eigen::Vector2d& a = p[i];
    const Eigen::Vector2d& b = p[(i + 1) % p.size()];
    polygon.area += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  return polygon;
}

}  // namespace actpoly
