#pragma once

// Small summands whose Minkowski sums are known by hand, for the unit tests
// of the walk's parts.

#include <Eigen/Core>
#include <vector>

#include "minkowski/facet_walk.h"

namespace actpoly::internal::minkowski::testing {

/** The summands of a walk in R^dimension, as FacetWalk sets them up (the
 * points as given, not centred). */
inline SummandSet Set(const std::vector<PointSummand>& summands, int dimension) {
  SummandSet set;
  set.Resize(static_cast<int>(summands.size()));
  for (int i = 0; i < set.size(); ++i) set[i].Reset(summands[i].points, summands[i].facets, dimension, nullptr);
  return set;
}

/** The segment from a to b. */
inline PointSummand Segment(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  PointSummand s;
  s.points.resize(a.size(), 2);
  s.points << a, b;
  s.facets = {0b01, 0b10};
  return s;
}

/** The triangle (0, 0), (1, 0), (0, 1). */
inline PointSummand Triangle() {
  PointSummand s;
  s.points.resize(2, 3);
  s.points << 0, 1, 0,  //
      0, 0, 1;
  s.facets = {0b011, 0b110, 0b101};
  return s;
}

/** The cube [0, side]³, vertex j at the bits of j (x bit 0, y bit 1, z bit 2). */
inline PointSummand Cube(double side) {
  PointSummand s;
  s.points.resize(3, 8);
  for (int j = 0; j < 8; ++j) s.points.col(j) = side * Eigen::Vector3d(j & 1, (j >> 1) & 1, (j >> 2) & 1);
  for (int axis = 0; axis < 3; ++axis) {
    Mask low = 0, high = 0;
    for (int j = 0; j < 8; ++j) ((j >> axis) & 1 ? high : low) |= Mask{1} << j;
    s.facets.push_back(low);
    s.facets.push_back(high);
  }
  return s;
}

/** The segments [−e_i, e_i] of R⁶: their sum is the cube [−1, 1]⁶. */
inline std::vector<PointSummand> CubeSegments() {
  std::vector<PointSummand> segments;
  for (int axis = 0; axis < 6; ++axis) {
    segments.push_back(Segment(-Eigen::VectorXd::Unit(6, axis), Eigen::VectorXd::Unit(6, axis)));
  }
  return segments;
}

}  // namespace actpoly::internal::minkowski::testing
