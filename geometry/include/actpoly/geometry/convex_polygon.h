#pragma once

#include <Eigen/Core>

namespace actpoly {

/** A convex polygon in the plane: its vertices counter-clockwise, with no
 * repeated or collinear ones, and its area (zero for a segment or a point). */
struct ConvexPolygon {
  Eigen::Matrix2Xd vertices;
  double area = 0.0;
};

/**
 * The polygon of `points` that are already its vertices, in any order:
 * ordered counter-clockwise about their centroid, repeated points (within
 * tol) and points within tol of the segment joining their neighbours
 * dropped.
 */
ConvexPolygon OrderConvexPolygon(const Eigen::Matrix2Xd& points, double tol);

}  // namespace actpoly
