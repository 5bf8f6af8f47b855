#pragma once

#include <Eigen/Core>

/** @file
 * Named tolerance defaults. actpoly's inexact predicates take their tolerance
 * explicitly; these are the defaults callers and backends start from.
 *
 * Scale policy: the relative tolerances below are multiplied by the data's
 * scale (DataScale: the largest absolute coordinate) before use, so the same
 * polytope expressed in N or in kN has the same combinatorics. H-rep rows are
 * unit-normalised, so a tolerance on a row residual is a distance.
 */

namespace actpoly {

/** A generator lies on a hyperplane (incidence) when its distance to it is
 * below this fraction of the data's scale: 1e-9 of a 100 N force is 0.1 µN. */
inline constexpr double kRelativeIncidenceTolerance = 1e-9;

/** A conversion result passes verification when no generator violates an
 * inequality by more than this fraction of the data's scale: 1e-7 of a
 * 100 N force is 10 µN. Looser than the incidence tolerance because it judges
 * results computed in other arithmetic (cddlib's floating point, say). */
inline constexpr double kRelativeVerificationTolerance = 1e-7;

/** A direction counts as spanned (rank, affine hull) when the data extend
 * along it by more than this fraction of the data's scale. */
inline constexpr double kRelativeRankTolerance = 1e-9;

/** Feasibility and optimality tolerance of the dense LP, relative to the
 * scale of its right-hand side. */
inline constexpr double kRelativeLpTolerance = 1e-9;

/** The default tolerance of membership and feasibility queries (a wrench in
 * an H-rep, the lifted LP, the margin): a row may be violated by this
 * fraction of max(1, the data's scale), 1e-9 of an 800 N weight is 0.8 µN. */
inline constexpr double kRelativeQueryTolerance = 1e-9;

/** Bounding boxes of converted sets, used as variable bounds of LPs, are
 * padded by this fraction of their extent so that their own vertices stay
 * strictly inside. */
inline constexpr double kRelativeBoxPadding = 1e-9;

/** A limit binds at an optimum when its row is tight to this fraction of
 * 1 + |b| (looser than incidence: the optimum comes from another route). */
inline constexpr double kRelativeTightnessTolerance = 1e-7;

/** Simplex pivots smaller than this fraction of the largest candidate entry
 * are not taken: they would make the basis nearly singular. */
inline constexpr double kRelativePivotTolerance = 1e-9;

/** Two unit normals are the same when they differ by less than this (a
 * cosine's worth, dimensionless). */
inline constexpr double kUnitNormalTolerance = 1e-9;

/** Inverse kinematics has converged when the foot is this close to its
 * target, in metres (0.1 nm: far below any encoder's resolution). */
inline constexpr double kFootPositionTolerance = 1e-10;

/** Joint angles this far outside a limit, in radians, still count as within
 * it (rounding of a solution that lies on the limit). */
inline constexpr double kJointLimitTolerance = 1e-9;

/** The largest absolute entry of `values`, or 1 when all are zero: the unit
 * that relative tolerances are multiplied by. */
double DataScale(const Eigen::Ref<const Eigen::MatrixXd>& values);

}  // namespace actpoly
