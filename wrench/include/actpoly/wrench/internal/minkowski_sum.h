#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "actpoly/backends/backend.h"
#include "actpoly/wrench/sum_workspace.h"

namespace actpoly::internal {

/** One summand G·Q of a Minkowski sum in R⁶: a bounded polytope Q ⊂ R³
 * (its vertices and, for each of its facets, the vertices on it; its
 * inequalities A x ≤ b, which ExactMinkowskiSum decides on) and the
 * 6×3 map G. */
struct Summand {
  Eigen::Matrix<double, 6, 3> G;
  Eigen::Matrix3Xd vertices;
  std::vector<std::vector<int>> facet_vertices;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
};

/** The largest summand count and per-summand vertex count the structured
 * sum handles (faces are 64-bit vertex sets). */
inline constexpr int kMaxSummands = 8;
inline constexpr int kMaxSummandVertices = 64;

/**
 * Σ_i G_i Q_i by walking from facet to facet (docs/design.md §4). A face of the
 * sum is the tuple (S_1, …, S_L) of the summands' faces that maximise the
 * same direction; it is a facet when its directions span the sum's affine
 * hull minus one. From one facet, each ridge (a facet of the facet: when the
 * S_i's directions are independent, a facet of one S_i with the others
 * kept; otherwise enumerated from the faces of the S_i) is a hinge: rotating
 * the facet's normal about it until another vertex of some summand becomes
 * tight gives the neighbouring facet. A ridge whose two facets are both
 * found is not crossed. Facets are keyed by their face tuples, so no
 * floating comparison decides identity.
 *
 * Returns the H-rep (unit rows, the affine hull as equalities when the sum is
 * lower-dimensional) and, when `with_vertices`, the extreme points (sums of
 * one vertex per summand) with the facet incidence. Status kUnsupported when
 * there are more than kMaxSummands summands or a summand has more than
 * kMaxSummandVertices vertices; kNumericalFailure (with the step in the
 * message) when a near-degenerate tie leaves a rotation off a facet. The
 * walk's tables are `workspace`'s, or the call's own when it is null.
 */
Conversion StructuredMinkowskiSum(const std::vector<Summand>& summands, bool with_vertices,
                                  SumWorkspace* workspace = nullptr);

/**
 * Σ_i G_i Q_i of full dimension, exact on the summands as given: the exact
 * walk (minkowski/exact_walk.h) decides a few choices of the summands' faces
 * per ridge (minkowski/facet_enumeration.h decides each). Slower than the
 * floating walk, and certain where its tolerances meet ties. Returns the
 * H-rep (unit rows) and, when `with_vertices`, the vertices with the facet
 * incidence; kNumericalFailure (why in the message) when the sum is not of
 * full dimension or a budget would be exceeded (choices, choices needing
 * rational arithmetic, rows checked for exact dependence); kUnsupported
 * and kEmpty as StructuredMinkowskiSum. The walk's tables are
 * `workspace`'s, or the call's own when it is null.
 */
Conversion ExactMinkowskiSum(const std::vector<Summand>& summands, bool with_vertices,
                             SumWorkspace* workspace = nullptr);

/** The polygon in which a plane cuts a sum: the facets it crosses, in
 * counter-clockwise order (rows A x ≤ b), and the corners, in the plane's
 * coordinates, where each facet's edge ends. */
struct PlaneSection {
  ConversionStatus status = ConversionStatus::kNumericalFailure;  ///< kOk, else `message` says why not
  std::string message;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::Matrix2Xd corners;
};

/**
 * Where the plane {w0 + M c : c ∈ R²} cuts Σ_i G_i Q_i, without the rest of
 * the sum: the walk of StructuredMinkowskiSum over only the facets the plane
 * crosses, from the facet at `normal` (an outward normal of the sum at a
 * point of the section) from ridge to ridge around the section, and around
 * a corner where the plane passes through a face of codimension three or
 * more. Each facet is a true facet of the sum (the walk's), and the polygon
 * is checked to close convexly with every corner inside every facet walked.
 * Status kNumericalFailure (with the reason) when the sum is not of full
 * dimension, the section is not a polygon (it touches the sum in a segment
 * or a point) or a check fails: the caller then cuts the whole H-rep.
 */
PlaneSection StructuredPlaneSection(const std::vector<Summand>& summands, const Eigen::Matrix<double, 6, 1>& w0,
                                    const Eigen::Matrix<double, 6, 2>& M, const Eigen::Matrix<double, 6, 1>& normal);

/** Σ_i G_i Q_i as the hull of every vertex sum, by `backend`: the slow,
 * independent route. Rays (unbounded summands) are mapped and added. */
Conversion GenericMinkowskiSum(const std::vector<Eigen::Matrix<double, 6, 3>>& G,
                               const std::vector<VPolytope>& summands, const ConversionBackend& backend);

/**
 * The H-rep of the zonotope c + Σ_j [−1, 1] g_j (generators as the columns
 * of `generators`, in R⁶): for every set of (k − 1) generators spanning a
 * hyperplane of the zonotope's k-dimensional linear hull, the normal u gives
 * the facets ±uᵀx ≤ ±uᵀc + Σ_j |uᵀg_j| (Althoff et al. 2010); hyperplanes
 * spanned by several subsets are one facet pair, keyed by the set of
 * generators they contain. At most 64 generators.
 */
Conversion ZonotopeHRepresentation(const Eigen::MatrixXd& generators, const Eigen::VectorXd& center);

}  // namespace actpoly::internal
