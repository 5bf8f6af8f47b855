#pragma once

// The polygon in which a plane cuts a sum, by walking only the facets the
// plane crosses (StructuredPlaneSection).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "facet_walk.h"

namespace actpoly::internal::minkowski {

/**
 * The section of a full-dimensional sum (k = 6) by the plane z(c) = p0 + D c
 * (c ∈ R², the walk's coordinates): from the facet reached from u (an
 * outward normal of the sum at a point of the section), along each facet's
 * edge of the section (Section) to the ridge where it ends, and across that
 * ridge, counter-clockwise until the walk is back. Where an edge ends on
 * several ridges at once (the plane passes through a face of codimension
 * three or more), the next edge is found among the facets around that
 * corner (NextAtCorner). Checked on the way: each edge begins where the
 * last one ended and turns left, the turns add up to one winding, no facet
 * is met twice, and every corner is on the inner side of every facet
 * walked.
 */
class SectionWalk {
 public:
  /** The plane, with the tolerances of the walk's summands: `tol` for
   * incidence, `corner_tol` for corners computed from different facets
   * (rounding apart, far inside the verification tolerance). */
  SectionWalk(FacetWalk& walk, const Vec6& p0, const Eigen::Matrix<double, 6, 2>& D);

  /** The facets crossed, in order, and the corners (corner e ends edge e).
   * False (with message()) when a check fails or the section is not a
   * polygon (it touches the sum in a segment or a point): the caller then
   * cuts the whole H-rep. */
  bool Walk(const Vec6& u, std::vector<int>& facets, std::vector<Eigen::Vector2d>& corners);

  const std::string& message() const { return message_; }

 private:
  /** Where a facet meets the plane: the points c = base + τ t, τ ∈ [lo,
   * hi], t the counter-clockwise direction about the section; the facet's
   * ridges bound τ, and `exits` are those at hi (within tolerance). */
  struct Edge {
    Eigen::Vector2d base, t;
    double lo = 0.0, hi = 0.0;
    std::vector<Ridge> exits;
    Eigen::Vector2d Point(double tau) const { return base + tau * t; }
  };
  enum class Meets { kEdge, kPoint, kNot };

  bool Fail(const std::string& why) {
    message_ = why;
    return false;
  }
  bool Same(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const { return (D_ * (a - b)).norm() <= corner_tol_; }

  /** Facet f's part of the section: an edge, one point, or nothing (also
   * when the plane is parallel to the facet or runs along one of its
   * ridges, which a section through facets and ridges never does). */
  Meets Section(int f, Edge& edge);

  /** The facet whose edge of the section begins at `corner`, to `next`: a
   * breadth-first search from facet f over the facets through the corner's
   * point, crossing their ridges through it. −1 (with message()) when none
   * is found among the first few hundred. */
  int NextAtCorner(int f, const Eigen::Vector2d& corner, Edge& next);

  FacetWalk& walk_;
  Vec6 p0_;
  Eigen::Matrix<double, 6, 2> D_;
  double tol_, corner_tol_;
  std::string message_;
  // Scratch of Section: a facet's ridges and their crossing parameters.
  std::vector<Ridge> ridges_;
  std::vector<double> taus_;
};

}  // namespace actpoly::internal::minkowski
