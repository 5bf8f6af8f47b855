#include <cmath>
#include <numbers>

#include "facet_walk.h"

namespace actpoly::internal::minkowski {

bool FacetWalk::WalkSection(const Vec6& p0, const Eigen::Matrix<double, 6, 2>& D, Vec6 u, std::vector<int>& facets,
                            std::vector<Eigen::Vector2d>& corners) {
  ACTPOLY_DEMAND(k_ == 6);
  if (!LiftToFacet(u)) return Fail("no facet at the section");
  int start = AddFacet(u, Support(u));
  if (start < 0) return broken_ ? false : Fail("no facet at the section");
  double extent = 0.0;
  for (int i = 0; i < L_; ++i) extent += W_[i].colwise().norm().maxCoeff();
  const SectionPlane plane{p0, D, kRelativeIncidenceTolerance * extent, kRelativeVerificationTolerance * extent};
  facets.clear();
  corners.clear();
  SectionEdge edge;
  const Meets meets = Section(start, plane, edge);
  if (meets == Meets::kNot) return Fail("the section misses the facet it starts from");
  if (meets == Meets::kPoint) {
    // The start touches the plane at a corner only: begin at a facet
    // around it whose edge begins there.
    start = NextAtCorner(start, edge.Point(edge.lo), plane, edge);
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
    SectionEdge next;
    int g = -1;
    if (edge.exits.size() == 1) {
      FacetFrame frame(f);
      g = Neighbour(frame, edge.exits.front());
      if (g < 0) return false;
      if (Section(g, plane, next) != Meets::kEdge || !plane.Same(next.Point(next.lo), corner)) g = -1;
    }
    if (g < 0) g = NextAtCorner(f, corner, plane, next);
    if (g < 0) return false;
    const double cross = edge.t.x() * next.t.y() - edge.t.y() * next.t.x();
    if (!(cross > 0.0)) return Fail("the section turns right at a corner");
    turned += std::atan2(cross, edge.t.dot(next.t));
    f = g;
    edge = std::move(next);
  }
  if (std::abs(turned - 2.0 * std::numbers::pi) > 1e-6) return Fail("the section winds more than once");
  for (const Eigen::Vector2d& corner : corners) {
    const Vec6 z = p0 + D * corner;
    for (const int f : facets) {
      if (tables_.normals[f].dot(z) > tables_.values[f] + plane.corner_tol) {
        return Fail("a corner of the section is outside a facet walked");
      }
    }
  }
  return true;
}

int FacetWalk::NextAtCorner(int f, const Eigen::Vector2d& corner, const SectionPlane& plane, SectionEdge& next) {
  constexpr size_t kMaxAround = 512;
  const Vec6 x = plane.p0 + plane.D * corner;
  std::vector<int> seen{f};
  std::vector<std::pair<int, Ridge>> todo;
  std::vector<Ridge> ridges;
  auto through = [&](int g) {
    ridges.clear();
    FacetFrame frame(g);
    if (!Ridges(frame, ridges, true)) return false;
    for (const Ridge& ridge : ridges) {
      if (RidgeValue(ridge) - ridge.normal.dot(x) <= plane.tol) todo.emplace_back(g, ridge);
    }
    return true;
  };
  if (!through(f)) return -1;
  for (size_t q = 0; q < todo.size() && seen.size() < kMaxAround; ++q) {
    FacetFrame frame(todo[q].first);
    const int g = Neighbour(frame, todo[q].second);
    if (g < 0) return -1;
    if (std::find(seen.begin(), seen.end(), g) != seen.end()) continue;
    seen.push_back(g);
    if (Section(g, plane, next) == Meets::kEdge && plane.Same(next.Point(next.lo), corner)) return g;
    if (!through(g)) return -1;
  }
  Fail("no edge of the section leaves a corner");
  return -1;
}

FacetWalk::Meets FacetWalk::Section(int f, const SectionPlane& plane, SectionEdge& edge) {
  const Vec6 u = tables_.normals[f];
  const Eigen::Vector2d a = plane.D.transpose() * u;  // the facet's row in c
  const double a_norm = a.norm();
  if (!(a_norm > kRelativeRankTolerance * plane.D.norm())) return Meets::kNot;
  edge.t = Eigen::Vector2d(-a.y(), a.x()) / a_norm;
  edge.base = a * ((tables_.values[f] - u.dot(plane.p0)) / (a_norm * a_norm));
  const Vec6 z = plane.p0 + plane.D * edge.base, dz = plane.D * edge.t;
  const double step = dz.norm();  // z moves by step per unit of τ
  std::vector<Ridge>& ridges = tables_.ridges;
  ridges.clear();
  FacetFrame frame(f);
  if (!Ridges(frame, ridges, true)) return Meets::kNot;
  std::vector<double>& taus = tables_.section_taus;
  taus.clear();
  edge.lo = -INFINITY;
  edge.hi = INFINITY;
  for (const Ridge& ridge : ridges) {
    const double s = ridge.normal.dot(dz), rhs = RidgeValue(ridge) - ridge.normal.dot(z);
    if (std::abs(s) <= kRelativeRankTolerance * step) {
      if (rhs <= plane.tol) return Meets::kNot;  // along the ridge, or outside the facet
      taus.push_back(NAN);
      continue;
    }
    taus.push_back(rhs / s);
    if (s < 0.0) edge.lo = std::max(edge.lo, rhs / s);
    if (s > 0.0) edge.hi = std::min(edge.hi, rhs / s);
  }
  if (!std::isfinite(edge.lo) || !std::isfinite(edge.hi)) return Meets::kNot;
  const double length = (edge.hi - edge.lo) * step;
  if (length < -plane.tol) return Meets::kNot;
  edge.exits.clear();
  for (size_t q = 0; q < ridges.size(); ++q) {
    if (ridges[q].normal.dot(dz) > 0.0 && (edge.hi - taus[q]) * step <= plane.tol) edge.exits.push_back(ridges[q]);
  }
  return length > plane.tol ? Meets::kEdge : Meets::kPoint;
}

}  // namespace actpoly::internal::minkowski
