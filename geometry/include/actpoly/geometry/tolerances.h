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

/** The largest absolute entry of `values`, or 1 when all are zero: the unit
 * that relative tolerances are multiplied by. */
double DataScale(const Eigen::Ref<const Eigen::MatrixXd>& values);

}  // namespace actpoly
