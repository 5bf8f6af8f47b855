#include "actpoly/backends/backend.h"

#include <chrono>
#include <string>
#include <vector>

#include "actpoly/backends/internal/canonical_form.h"
#include "actpoly/geometry/affine_hull.h"
#include "actpoly/geometry/demand.h"
#include "actpoly/geometry/interior.h"
#include "actpoly/geometry/tolerances.h"
#include "conversion_steps.h"

namespace actpoly {
namespace {

using Clock = std::chrono::steady_clock;

// A conversion by `fill`, named after the backend and timed.
template <typename Fill>
Conversion Timed(const std::string& backend, const Fill& fill) {
  const Clock::time_point start = Clock::now();
  Conversion out;
  out.diagnostics.backend = backend;
  fill(out);
  out.diagnostics.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

// Incidence gathered from a CanonicalForm, plus `lines` rays (indices after
// the form's own rays) that lie on every facet.
Incidence WithLines(Incidence incidence, int first_line, int lines) {
  for (auto& rays : incidence.facet_rays) {
    for (int l = 0; l < lines; ++l) rays.push_back(first_line + l);
  }
  return incidence;
}

}  // namespace

std::string_view ToString(ConversionStatus status) {
  switch (status) {
    case ConversionStatus::kOk:
      return "ok";
    case ConversionStatus::kUnbounded:
      return "unbounded";
    case ConversionStatus::kEmpty:
      return "empty";
    case ConversionStatus::kVerificationFailed:
      return "verification failed";
    case ConversionStatus::kNumericalFailure:
      return "numerical failure";
    case ConversionStatus::kUnsupported:
      return "unsupported";
  }
  return "unknown";
}

std::ostream& operator<<(std::ostream& os, ConversionStatus status) { return os << ToString(status); }

int Conversion::dimension() const {
  if (status == ConversionStatus::kEmpty) return -1;
  return h_rep->ambient_dimension() - h_rep->num_equalities();
}

ConversionBackend::CoreOutcome::CoreOutcome() = default;
ConversionBackend::CoreOutcome::CoreOutcome(CoreOutcome&&) noexcept = default;
ConversionBackend::CoreOutcome& ConversionBackend::CoreOutcome::operator=(CoreOutcome&&) noexcept = default;
ConversionBackend::CoreOutcome::~CoreOutcome() = default;

Conversion ConversionBackend::ToHRepresentation(const VPolytope& P) const {
  return Timed(name_, [&](Conversion& out) { FillHRepresentation(P, out); });
}

Conversion ConversionBackend::ToVRepresentation(const HPolytope& P) const {
  return Timed(name_, [&](Conversion& out) { FillVRepresentation(P, out); });
}

void ConversionBackend::FillHRepresentation(const VPolytope& P, Conversion& out) const {
  const int dim = P.ambient_dimension();
  if (!internal::CheckCapabilities(*this, dim, [&P] { return P.num_rays() > 0; }, out)) return;
  if (P.IsEmpty()) {
    internal::SetEmpty(out, dim);
    return;
  }

  const double scale = DataScale(P.vertices());
  const double tol = kRelativeIncidenceTolerance * scale;
  const AffineHull hull = ComputeAffineHull(P, kRelativeRankTolerance);
  const int k = hull.dimension();
  const bool full = k == dim;
  // A lower-dimensional set is converted in k of its coordinates, ones onto
  // which its affine hull projects one-to-one (so that exact data stay
  // exact); a facet aᵀz ≤ β there holds on the hull as it is.
  const std::vector<int> coordinates = full ? std::vector<int>() : internal::PivotCoordinates(hull.basis);
  const Eigen::MatrixXd projected_points =
      full ? Eigen::MatrixXd() : Eigen::MatrixXd(P.vertices()(coordinates, Eigen::all));
  const Eigen::MatrixXd projected_rays =
      full ? Eigen::MatrixXd() : internal::NormaliseColumns(P.rays()(coordinates, Eigen::all));
  const Eigen::MatrixXd& Z = full ? P.vertices() : projected_points;
  const Eigen::MatrixXd& Rz = full ? P.rays() : projected_rays;

  Eigen::MatrixXd A_x(0, dim);
  Eigen::VectorXd b_x(0);
  internal::CanonicalForm form;
  if (k == 0) {
    form.vertex_columns = {0};
  } else {
    CoreFacets core = DoFacets(Z, Rz);
    if (!internal::TakeOutcome(core, out)) return;
    std::vector<int> rows = internal::Iota(core.A.rows());
    internal::NormaliseRows(core.A, core.b, rows, kRelativeRankTolerance);
    if (core.form && static_cast<Eigen::Index>(rows.size()) == core.A.rows()) {
      form = std::move(*core.form);
      ACTPOLY_DEMAND(form.incidence.num_facets() == static_cast<int>(form.facet_rows.size()));
    } else {
      form = internal::Canonicalise(core.A, core.b, Z, Rz, tol);
    }
    A_x = core.A(form.facet_rows, Eigen::all);
    b_x = core.b(form.facet_rows);
    if (!full) {
      // Lift, then remove the part of each normal along the equalities'
      // normals (C x = d on the set), for one canonical row per facet.
      Eigen::MatrixXd lifted = Eigen::MatrixXd::Zero(A_x.rows(), dim);
      lifted(Eigen::all, coordinates) = A_x;
      const Eigen::MatrixXd along = lifted * hull.C.transpose();
      A_x = lifted - along * hull.C;
      b_x -= along * hull.d;
    }
  }
  out.h_rep = HPolytope(A_x, b_x, hull.C, hull.d);
  out.v_rep = VPolytope(P.vertices()(Eigen::all, form.vertex_columns), P.rays()(Eigen::all, form.ray_columns));
  out.incidence = std::move(form.incidence);
  out.status = out.v_rep->num_rays() > 0 ? ConversionStatus::kUnbounded : ConversionStatus::kOk;
  internal::Verify(internal::MaxViolation(*out.h_rep, P.vertices(), P.rays(), scale), scale,
                   out.v_rep->num_vertices() > 0, "input generator violates an output inequality", out);
}

void ConversionBackend::FillVRepresentation(const HPolytope& P, Conversion& out) const {
  const int dim = P.ambient_dimension();
  if (!internal::CheckCapabilities(*this, dim, [&P] { return !P.IsEmpty() && !P.IsBounded(); }, out)) return;
  const double scale = std::max(DataScale(P.b()), DataScale(P.d()));
  const double tol = kRelativeIncidenceTolerance * scale;

  // 1. The pointed, full-column-rank system A_y y ≤ b_y the core sees.
  internal::PointedReduction reduction = internal::ReduceToPointed(P, tol);
  if (reduction.empty) {
    internal::SetEmpty(out, dim);
    return;
  }
  const bool reduce = reduction.reduced;
  const Eigen::MatrixXd& A_y = reduce ? reduction.A_y : P.A();
  const Eigen::VectorXd& b_y = reduce ? reduction.b_y : P.b();
  const Eigen::Index core_dimension = A_y.cols();

  // 2. A core that needs an interior point: without one, re-enter with the
  // implicit equalities as equalities.
  if (capabilities_.needs_interior_point && core_dimension > 0) {
    bool empty = false;
    if (std::optional<HPolytope> flat = internal::WithImplicitEqualities(P, reduction, tol, empty)) {
      FillVRepresentation(*flat, out);
      return;
    }
    if (empty) {
      internal::SetEmpty(out, dim);
      return;
    }
  }

  // 3. The core's generators, and their canonical form.
  Eigen::MatrixXd Py = Eigen::MatrixXd::Zero(0, 1);
  Eigen::MatrixXd Ry(0, 0);
  internal::CanonicalForm form;
  bool lower_dimensional = P.num_equalities() > 0;
  if (core_dimension == 0) {
    form.vertex_columns = {0};
  } else {
    CoreGenerators core = DoGenerators(A_y, b_y);
    const bool succeeded = internal::TakeOutcome(core, out);
    if (core.status == ConversionStatus::kEmpty) {
      internal::SetEmpty(out, dim);
      return;
    }
    if (!succeeded) return;
    Py = std::move(core.points);
    Ry = internal::NormaliseColumns(std::move(core.rays));
    if (Py.cols() == 0) {
      out.status = ConversionStatus::kNumericalFailure;
      out.diagnostics.message += "the backend returned no point for a nonempty set";
      return;
    }
    form = internal::CanonicaliseGenerators(A_y, b_y, Py, Ry, std::move(core.form), tol, lower_dimensional);
  }

  // 4. Back to x.
  auto [vertices, rays] = internal::LiftGenerators(reduction, std::move(Py), std::move(Ry), form, dim);
  const Eigen::Index lines = reduction.L.cols();
  out.v_rep = VPolytope(std::move(vertices), std::move(rays));
  Eigen::MatrixXd C(0, dim);
  Eigen::VectorXd d(0);
  if (lower_dimensional) {
    const AffineHull hull_x = ComputeAffineHull(*out.v_rep, kRelativeRankTolerance);
    C = hull_x.C;
    d = hull_x.d;
  }
  out.h_rep = HPolytope(P.A()(form.facet_rows, Eigen::all), P.b()(form.facet_rows), C, d);
  out.incidence =
      WithLines(std::move(form.incidence), static_cast<int>(form.ray_columns.size()), static_cast<int>(2 * lines));
  out.status = out.v_rep->num_rays() > 0 ? ConversionStatus::kUnbounded : ConversionStatus::kOk;
  internal::Verify(internal::MaxViolation(P, out.v_rep->vertices(), out.v_rep->rays(), scale), scale, true,
                   "output generator violates an input constraint", out);
}

}  // namespace actpoly
