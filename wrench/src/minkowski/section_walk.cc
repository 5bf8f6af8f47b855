#include "section_walk.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "actpoly/geometry/demand.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly::internal::minkowski {

SectionWalk::SectionWalk(FacetWalk& walk, const Vec6& p0, const Eigen::Matrix<double, 6, 2>& D)
    : walk_(walk),
      p0_(p0),
      D_(D),
      tol_(kRelativeIncidenceTolerance * walk.summands().Extent()),
      corner_tol_(kRelativeVerificationTolerance * walk.summands().Extent()) {}

bool SectionWalk::Walk(const Vec6& u, std::vector<int>& facets, std::vector<Eigen::Vector2d>& corners) {
  ACTPOLY_DEMAND(walk_.dimension() == 6);
  int start = walk_.FacetAt(u);
  if (start < 0) {
    std::string why = "no facet at the section: ";
    why += walk_.message();
    return Fail(why);
  }
  facets.clear();
  corners.clear();
  Edge edge;
  const Meets meets = Section(start, edge);
  if (meets == Meets::kNot) return Fail("the section misses the facet it starts from");
  if (meets == Meets::kPoint) {
    // The start touches the plane at a corner only: begin at a facet
    // around it whose edge begins there.
    start = NextAtCorner(start, edge.Point(edge.lo), edge);
    if (start < 0) return false;
  }
  double turned = 0.0;
  for (int f = start; facets.empty() || f != start;) {
    if (std::find(facets.begin(), facets.end(), f) != facets.end()) {
      return Fail("the section walk meets a facet twice");
    }
    const Eigen::Vector2d corner = edge.Point(edge.hi);
    facets.push_back(f);
    corners.push_back(corner);
    Edge next;
    int g = -1;
    if (edge.exits.size() == 1) {
      FacetWalk::FacetFrame frame(f);
      g = walk_.Cross(frame, edge.exits.front());
      if (g < 0) return Fail(walk_.message());
      if (Section(g, next) != Meets::kEdge || !Same(next.Point(next.lo), corner)) g = -1;
    }
    if (g < 0) g = NextAtCorner(f, corner, next);
    if (g < 0) return false;
    const double cross = edge.t.x() * next.t.y() - edge.t.y() * next.t.x();
    if (!(cross > 0.0)) return Fail("the section turns right at a corner");
    turned += std::atan2(cross, edge.t.dot(next.t));
    f = g;
    edge = std::move(next);
  }
  // One winding, up to the rounding of the turns' sum.
  constexpr double kWindingTolerance = 1e-6;
  if (std::abs(turned - 2.0 * std::numbers::pi) > kWindingTolerance) return Fail("the section winds more than once");
  for (const Eigen::Vector2d& corner : corners) {
    const Vec6 z = p0_ + D_ * corner;
    for (const int f : facets) {
      if (walk_.normal(f).dot(z) > walk_.value(f) + corner_tol_) {
        return Fail("a corner of the section is outside a facet walked");
      }
    }
  }
  return true;
}

int SectionWalk::NextAtCorner(int f, const Eigen::Vector2d& corner, Edge& next) {
  constexpr size_t kMaxAround = 512;
  const Vec6 x = p0_ + D_ * corner;
  std::vector<int> seen{f};
  std::vector<std::pair<int, Ridge>> todo;
  std::vector<Ridge> ridges;
  auto through = [&](int g) {
    ridges.clear();
    FacetWalk::FacetFrame frame(g);
    if (!walk_.Ridges(frame, ridges, true)) return Fail(walk_.message());
    for (const Ridge& ridge : ridges) {
      if (walk_.RidgeValue(ridge) - ridge.normal.dot(x) <= tol_) todo.emplace_back(g, ridge);
    }
    return true;
  };
  if (!through(f)) return -1;
  for (size_t q = 0; q < todo.size() && seen.size() < kMaxAround; ++q) {
    FacetWalk::FacetFrame frame(todo[q].first);
    const int g = walk_.Cross(frame, todo[q].second);
    if (g < 0) {
      Fail(walk_.message());
      return -1;
    }
    if (std::find(seen.begin(), seen.end(), g) != seen.end()) continue;
    seen.push_back(g);
    if (Section(g, next) == Meets::kEdge && Same(next.Point(next.lo), corner)) return g;
    if (!through(g)) return -1;
  }
  Fail("no edge of the section leaves a corner");
  return -1;
}

SectionWalk::Meets SectionWalk::Section(int f, Edge& edge) {
  const Vec6& u = walk_.normal(f);
  const Eigen::Vector2d a = D_.transpose() * u;  // the facet's row in c
  const double a_norm = a.norm();
  if (!(a_norm > kRelativeRankTolerance * D_.norm())) return Meets::kNot;
  edge.t = Eigen::Vector2d(-a.y(), a.x()) / a_norm;
  edge.base = a * ((walk_.value(f) - u.dot(p0_)) / (a_norm * a_norm));
  const Vec6 z = p0_ + D_ * edge.base, dz = D_ * edge.t;
  const double step = dz.norm();  // z moves by step per unit of τ
  ridges_.clear();
  FacetWalk::FacetFrame frame(f);
  if (!walk_.Ridges(frame, ridges_, true)) return Meets::kNot;
  taus_.clear();
  edge.lo = -INFINITY;
  edge.hi = INFINITY;
  for (const Ridge& ridge : ridges_) {
    const double s = ridge.normal.dot(dz), rhs = walk_.RidgeValue(ridge) - ridge.normal.dot(z);
    if (std::abs(s) <= kRelativeRankTolerance * step) {
      if (rhs <= tol_) return Meets::kNot;  // along the ridge, or outside the facet
      taus_.push_back(NAN);
      continue;
    }
    taus_.push_back(rhs / s);
    if (s < 0.0) edge.lo = std::max(edge.lo, rhs / s);
    if (s > 0.0) edge.hi = std::min(edge.hi, rhs / s);
  }
  if (!std::isfinite(edge.lo) || !std::isfinite(edge.hi)) return Meets::kNot;
  const double length = (edge.hi - edge.lo) * step;
  if (length < -tol_) return Meets::kNot;
  edge.exits.clear();
  for (size_t q = 0; q < ridges_.size(); ++q) {
    if (ridges_[q].normal.dot(dz) > 0.0 && (edge.hi - taus_[q]) * step <= tol_) edge.exits.push_back(ridges_[q]);
  }
  return length > tol_ ? Meets::kEdge : Meets::kPoint;
}

}  // namespace actpoly::internal::minkowski
