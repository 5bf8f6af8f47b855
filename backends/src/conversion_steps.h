#pragma once

// The steps ConversionBackend's two conversions share (backend.cc drives
// them): row and column normalisation, subspaces, the capability check and
// the verification of a result against its input.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "actpoly/backends/backend.h"
#include "actpoly/backends/internal/canonical_form.h"

namespace actpoly::internal {

/** Divides each row of A (and b) by its norm; rows of norm ≤ zero are
 * removed and their indices dropped from `index`. */
void NormaliseRows(Eigen::MatrixXd& A, Eigen::VectorXd& b, std::vector<int>& index, double zero);

/** 0, 1, …, n − 1. */
std::vector<int> Iota(Eigen::Index n);

Eigen::MatrixXd NormaliseColumns(Eigen::MatrixXd M);

/** An orthonormal basis of the row space of M (first) and of its kernel. */
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> RowSpaceAndKernel(const Eigen::MatrixXd& M, double relative_tol);

/** k coordinates onto which the span of the d × k basis projects
 * one-to-one: the pivot columns of basisᵀ, best conditioned first. */
std::vector<int> PivotCoordinates(const Eigen::MatrixXd& basis);

/** `out` becomes the empty set of R^dimension (verified). */
void SetEmpty(Conversion& out, int dimension);

/** Whether `backend` takes a set of this ambient dimension, and, when it
 * takes bounded sets only, one for which unbounded() (called only then: it
 * may cost LPs) is false; if not, `out` says why (kUnsupported). */
template <typename Unbounded>
bool CheckCapabilities(const ConversionBackend& backend, int dimension, const Unbounded& unbounded, Conversion& out) {
  const BackendCapabilities& can = backend.capabilities();
  if (can.max_dimension > 0 && dimension > can.max_dimension) {
    out.status = ConversionStatus::kUnsupported;
    out.diagnostics.message = backend.name() + " handles ambient dimension <= " + std::to_string(can.max_dimension);
    return false;
  }
  if (!can.unbounded && unbounded()) {
    out.status = ConversionStatus::kUnsupported;
    out.diagnostics.message = backend.name() + " handles bounded sets only (no rays), and this one is unbounded";
    return false;
  }
  return true;
}

/** Largest violation of A x ≤ b, C x = d by the points (A r ≤ 0, C r = 0 by
 * the rays); rays are unit and their violation is scaled to `scale`. */
double MaxViolation(const HPolytope& H, const Eigen::MatrixXd& points, const Eigen::MatrixXd& rays, double scale);

/** Marks `out` verified when `violation` ≤ the verification tolerance ×
 * scale (and `nonempty`); otherwise kVerificationFailed, with the message
 * "an <what> violates … by <violation>" appended. */
void Verify(double violation, double scale, bool nonempty, const std::string& what, Conversion& out);

/** Moves a core's status, fallback flag and message into `out`; returns
 * whether the core succeeded (kOk). */
template <typename Core>
bool TakeOutcome(Core& core, Conversion& out) {
  out.diagnostics.exact_fallback = core.exact_fallback;
  out.diagnostics.message = std::move(core.message);
  if (core.status == ConversionStatus::kOk) return true;
  out.status = core.status;
  return false;
}

/**
 * The system a backend core sees for { A x ≤ b, C x = d }: pointed and of
 * full column rank, A_y y ≤ b_y. Equalities and lines are reduced away:
 * x = x0 + N z with N spanning ker C, then z = Q y + L w with L spanning
 * ker(A N) (the lines), Q a selection of coordinates (so that exact data
 * stay exact). When `reduced` is false the system is P's own.
 */
struct PointedReduction {
  bool reduced = false;
  bool empty = false;       ///< the equalities, or a row void on the subspace, are infeasible
  Eigen::VectorXd x0;       ///< a point of C x = d
  Eigen::MatrixXd N;        ///< dim × (dim − rank C), spanning ker C
  Eigen::MatrixXd Q;        ///< the kept coordinates of z
  Eigen::MatrixXd L;        ///< the lines, in z (dim × 0 when not reduced)
  Eigen::MatrixXd A_y;      ///< rows unit-normalised
  Eigen::VectorXd b_y;
  std::vector<int> rows;    ///< row of A_y → row of P
};

/** @param tol incidence tolerance, a distance. */
PointedReduction ReduceToPointed(const HPolytope& P, double tol);

/**
 * The canonical form of { A_y y ≤ b_y } from the generators a core
 * returned: when some row is tight at every generator (an implicit
 * equality), within the generators' affine hull, and `lower_dimensional`
 * is set. `core_form` (may be null) is the core's own form, taken when the
 * set is full-dimensional.
 */
CanonicalForm CanonicaliseGenerators(const Eigen::MatrixXd& A_y, const Eigen::VectorXd& b_y, const Eigen::MatrixXd& Py,
                                     const Eigen::MatrixXd& Ry, std::unique_ptr<CanonicalForm> core_form, double tol,
                                     bool& lower_dimensional);

/** For a core that needs an interior point: P with the implicit equalities
 * of its pointed system (found by LP when its inscribed ball has radius 0)
 * moved into its equalities, or std::nullopt when it has an interior (or is
 * empty: then `empty` is set). */
std::optional<HPolytope> WithImplicitEqualities(const HPolytope& P, const PointedReduction& reduction, double tol,
                                                bool& empty);

/** The core's generators back in x, as `form` keeps them: points x0 + N Q y,
 * rays N Q r, and the lines ± N L (a core that returns its form lists every
 * generator it returns, in order); `form`'s facet rows become P's. */
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> LiftGenerators(const PointedReduction& reduction, Eigen::MatrixXd Py,
                                                           Eigen::MatrixXd Ry, CanonicalForm& form, int dimension);

}  // namespace actpoly::internal
