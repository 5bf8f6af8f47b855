#include "actpoly/backends/backend.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <chrono>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "actpoly/backends/internal/canonical_form.h"
#include "actpoly/geometry/affine_hull.h"
#include "actpoly/geometry/demand.h"
#include "actpoly/geometry/interior.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The largest (M x)_i − rhs_i over the columns x of X (or, for rays,
// scale · (M x)_i), in absolute value when two_sided. Column-oriented loops
// that the compiler vectorises: this runs on every conversion.
double WorstRow(const Eigen::MatrixXd& M, const Eigen::VectorXd& rhs, const Eigen::MatrixXd& X, bool rays,
                double scale, bool two_sided) {
  if (M.cols() == 0) return 0.0;  // no rows survive in R⁰ (zero rows are dropped)
  constexpr Eigen::Index kBlock = 32;  // rows per pass, kept on the stack
  std::array<double, kBlock> value;
  double worst = 0.0;
  for (Eigen::Index first = 0; first < M.rows(); first += kBlock) {
    const Eigen::Index rows = std::min(kBlock, M.rows() - first);
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      // The first column initialises (a zeroing loop would become a memset).
      for (Eigen::Index k = 0; k < M.cols(); ++k) {
        const double* column = M.col(k).data() + first;
        const double x = X(k, j);
        for (Eigen::Index i = 0; i < rows; ++i) value[i] = (k == 0 ? 0.0 : value[i]) + column[i] * x;
      }
      for (Eigen::Index i = 0; i < rows; ++i) {
        const double v = rays ? scale * value[i] : value[i] - rhs[first + i];
        worst = std::max(worst, two_sided ? std::abs(v) : v);
      }
    }
  }
  return worst;
}

// Largest violation of A x ≤ b, C x = d by the points (A r ≤ 0, C r = 0 by
// the rays); rays are unit and their violation is scaled to `scale`.
double MaxViolation(const HPolytope& H, const Eigen::MatrixXd& points, const Eigen::MatrixXd& rays, double scale) {
  return std::max({WorstRow(H.A(), H.b(), points, false, scale, false), WorstRow(H.A(), H.b(), rays, true, scale, false),
                   WorstRow(H.C(), H.d(), points, false, scale, true), WorstRow(H.C(), H.d(), rays, true, scale, true)});
}

// Divides each row of A (and b) by its norm; rows of norm ≤ zero are removed
// and their indices dropped from `index`.
void NormaliseRows(Eigen::MatrixXd& A, Eigen::VectorXd& b, std::vector<int>& index, double zero) {
  std::vector<int> kept;
  for (int i = 0; i < A.rows(); ++i) {
    const double norm = A.row(i).norm();
    if (norm <= zero) continue;
    A.row(i) /= norm;
    b(i) /= norm;
    kept.push_back(i);
  }
  if (static_cast<int>(kept.size()) == A.rows()) return;
  A = A(kept, Eigen::all).eval();
  b = b(kept).eval();
  std::vector<int> kept_index;
  for (const int i : kept) kept_index.push_back(index[i]);
  index = std::move(kept_index);
}

Eigen::MatrixXd NormaliseColumns(Eigen::MatrixXd M) {
  for (Eigen::Index j = 0; j < M.cols(); ++j) M.col(j).normalize();
  return M;
}

// An orthonormal basis of the row space of M (first) and of its kernel.
std::pair<Eigen::MatrixXd, Eigen::MatrixXd> RowSpaceAndKernel(const Eigen::MatrixXd& M, double relative_tol) {
  const Eigen::Index n = M.cols();
  if (M.rows() == 0) return {Eigen::MatrixXd(n, 0), Eigen::MatrixXd::Identity(n, n)};
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
  svd.setThreshold(relative_tol);
  const Eigen::Index rank = svd.rank();
  return {svd.matrixV().leftCols(rank), svd.matrixV().rightCols(n - rank)};
}

std::string FormatScientific(double value) {
  std::ostringstream text;
  text << std::scientific << std::setprecision(3) << value;
  return text.str();
}

// k coordinates onto which the span of the d × k basis projects one-to-one:
// the pivot columns of basisᵀ, best conditioned first.
std::vector<int> PivotCoordinates(const Eigen::MatrixXd& basis) {
  if (basis.cols() == 0 || basis.rows() == 0) return {};  // Eigen's QR does not take empty matrices
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(basis.transpose());
  std::vector<int> pivots;
  for (Eigen::Index j = 0; j < basis.cols(); ++j) pivots.push_back(static_cast<int>(qr.colsPermutation().indices()(j)));
  std::sort(pivots.begin(), pivots.end());
  return pivots;
}

void SetEmpty(Conversion& out, int dimension) {
  out.status = ConversionStatus::kEmpty;
  out.h_rep = HPolytope::MakeEmpty(dimension);
  out.v_rep = VPolytope::MakeEmpty(dimension);
  out.incidence = {};
  out.diagnostics.verified = true;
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

Conversion ConversionBackend::ToHRepresentation(const VPolytope& P) const {
  const Clock::time_point start = Clock::now();
  Conversion out;
  out.diagnostics.backend = name_;
  FillHRepresentation(P, out);
  out.diagnostics.seconds = SecondsSince(start);
  return out;
}

ConversionBackend::CoreResult ConversionBackend::GeneratorsByPolarity(const Eigen::MatrixXd& A,
                                                                       const Eigen::VectorXd& b) const {
  CoreResult result;
  const InscribedBall ball = LargestInscribedBall(HPolytope(A, b));
  const double tol = kRelativeIncidenceTolerance * DataScale(b);
  if (ball.status == LpStatus::kOptimal && ball.radius < -tol) {
    result.status = ConversionStatus::kEmpty;
    return result;
  }
  if (ball.status != LpStatus::kOptimal || ball.radius <= tol) {
    result.status = ConversionStatus::kUnsupported;
    result.message = name_ + " needs an interior point; the set is lower-dimensional";
    return result;
  }
  const Eigen::VectorXd& centre = ball.centre;
  const Eigen::VectorXd slack = b - A * centre;
  const Eigen::MatrixXd dual = (A.array().colwise() / slack.array()).matrix().transpose();
  CoreResult facets = DoFacets(dual, Eigen::MatrixXd(A.cols(), 0));
  if (facets.status != ConversionStatus::kOk) return facets;
  const Eigen::VectorXd& beta = facets.second;
  if ((beta.array() <= 0.0).any()) {
    result.status = ConversionStatus::kUnsupported;
    result.message = "the set is unbounded; " + name_ + " handles bounded sets only";
    return result;
  }
  result.first = (facets.first.array().colwise() / beta.array()).matrix().transpose();
  result.first.colwise() += centre;
  result.rays.resize(A.cols(), 0);
  result.message = std::move(facets.message);
  return result;
}

void ConversionBackend::FillHRepresentation(const VPolytope& P, Conversion& out) const {
  const int dim = P.ambient_dimension();
  if (capabilities_.max_dimension > 0 && dim > capabilities_.max_dimension) {
    out.status = ConversionStatus::kUnsupported;
    out.diagnostics.message = name_ + " handles ambient dimension <= " + std::to_string(capabilities_.max_dimension);
    return;
  }
  if (!capabilities_.unbounded && P.num_rays() > 0) {
    out.status = ConversionStatus::kUnsupported;
    out.diagnostics.message = name_ + " does not handle rays";
    return;
  }
  if (P.IsEmpty()) {
    SetEmpty(out, dim);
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
  const std::vector<int> coordinates = full ? std::vector<int>() : PivotCoordinates(hull.basis);
  const Eigen::MatrixXd projected_points =
      full ? Eigen::MatrixXd() : Eigen::MatrixXd(P.vertices()(coordinates, Eigen::all));
  const Eigen::MatrixXd projected_rays = full ? Eigen::MatrixXd() : NormaliseColumns(P.rays()(coordinates, Eigen::all));
  const Eigen::MatrixXd& Z = full ? P.vertices() : projected_points;
  const Eigen::MatrixXd& Rz = full ? P.rays() : projected_rays;

  Eigen::MatrixXd A_x(0, dim);
  Eigen::VectorXd b_x(0);
  internal::CanonicalForm form;
  if (k == 0) {
    form.vertex_columns = {0};
  } else {
    CoreResult core = DoFacets(Z, Rz);
    out.diagnostics.exact_fallback = core.exact_fallback;
    out.diagnostics.message = core.message;
    if (core.status != ConversionStatus::kOk) {
      out.status = core.status;
      return;
    }
    std::vector<int> rows(core.first.rows());
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) rows[i] = i;
    NormaliseRows(core.first, core.second, rows, kRelativeRankTolerance);
    if (core.form && static_cast<Eigen::Index>(rows.size()) == core.first.rows()) {
      form = std::move(*core.form);
      ACTPOLY_DEMAND(form.incidence.num_facets() == static_cast<int>(form.facet_rows.size()));
    } else {
      form = internal::Canonicalise(core.first, core.second, Z, Rz, tol);
    }
    A_x = core.first(form.facet_rows, Eigen::all);
    b_x = core.second(form.facet_rows);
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

  const double violation = MaxViolation(*out.h_rep, P.vertices(), P.rays(), scale);
  out.diagnostics.verified = violation <= kRelativeVerificationTolerance * scale && out.v_rep->num_vertices() > 0;
  if (!out.diagnostics.verified) {
    out.status = ConversionStatus::kVerificationFailed;
    out.diagnostics.message += (out.diagnostics.message.empty() ? "" : "; ") +
                               std::string("an input generator violates an output inequality by ") +
                               FormatScientific(violation);
  }
}

Conversion ConversionBackend::ToVRepresentation(const HPolytope& P) const {
  const Clock::time_point start = Clock::now();
  Conversion out;
  out.diagnostics.backend = name_;
  FillVRepresentation(P, out);
  out.diagnostics.seconds = SecondsSince(start);
  return out;
}

void ConversionBackend::FillVRepresentation(const HPolytope& P, Conversion& out) const {
  const int dim = P.ambient_dimension();
  if (capabilities_.max_dimension > 0 && dim > capabilities_.max_dimension) {
    out.status = ConversionStatus::kUnsupported;
    out.diagnostics.message = name_ + " handles ambient dimension <= " + std::to_string(capabilities_.max_dimension);
    return;
  }
  const double scale = std::max(DataScale(P.b()), DataScale(P.d()));
  const double tol = kRelativeIncidenceTolerance * scale;
  if (!capabilities_.unbounded && !P.IsEmpty() && !P.IsBounded()) {
    out.status = ConversionStatus::kUnsupported;
    out.diagnostics.message = name_ + " handles bounded sets only, and this one is unbounded";
    return;
  }

  // The core sees a pointed, full-column-rank system A_y y ≤ b_y. Usually
  // that is P itself; equalities and lines are reduced away first:
  // x = x0 + N z with N spanning ker C, then z = Q y + L w with L spanning
  // ker(A N) (the lines).
  const auto full_column_rank = [](const Eigen::MatrixXd& A) {
    internal::SpanCounter span(static_cast<int>(A.cols()), kRelativeRankTolerance);
    for (Eigen::Index i = 0; i < A.rows() && span.rank() < A.cols(); ++i) span.Add(A.row(i));
    return span.rank() == A.cols();
  };
  const bool reduce = P.num_equalities() > 0 || !full_column_rank(P.A());
  Eigen::VectorXd x0;
  Eigen::MatrixXd N;
  Eigen::MatrixXd Q;
  Eigen::MatrixXd L(dim, 0);
  Eigen::MatrixXd A_reduced;
  Eigen::VectorXd b_reduced;
  std::vector<int> rows;  // reduced row → row of P, when reduced
  if (reduce) {
    x0 = Eigen::VectorXd::Zero(dim);
    N = Eigen::MatrixXd::Identity(dim, dim);
    if (P.num_equalities() > 0) {
      x0 = P.C().completeOrthogonalDecomposition().solve(P.d());
      if ((P.C() * x0 - P.d()).cwiseAbs().maxCoeff() > tol) {
        SetEmpty(out, dim);
        return;
      }
      N = RowSpaceAndKernel(P.C(), kRelativeRankTolerance).second;
    }
    Eigen::MatrixXd A_z = P.A() * N;
    Eigen::VectorXd b_z = P.b() - P.A() * x0;
    rows.resize(P.num_inequalities());
    for (int i = 0; i < P.num_inequalities(); ++i) {
      // A row that vanishes on the subspace reads 0 ≤ b_z: void, or infeasible.
      if (A_z.row(i).norm() <= kRelativeRankTolerance && b_z(i) < -tol) {
        SetEmpty(out, dim);
        return;
      }
      rows[i] = i;
    }
    NormaliseRows(A_z, b_z, rows, kRelativeRankTolerance);
    // The pointed part in coordinates rather than in an orthonormal basis,
    // so that exact data stay exact: drop ℓ coordinates onto which the lines
    // project one-to-one (the pivots of Lᵀ); every line meets { x_J = 0 } in
    // one point, so the rest of the coordinates see a pointed set.
    L = RowSpaceAndKernel(A_z, kRelativeRankTolerance).second;
    std::vector<int> coordinates;
    {
      const std::vector<int> along_lines = PivotCoordinates(L);
      for (int c = 0; c < A_z.cols(); ++c) {
        if (std::find(along_lines.begin(), along_lines.end(), c) == along_lines.end()) coordinates.push_back(c);
      }
    }
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(A_z.cols(), A_z.cols());
    Q = identity(Eigen::all, coordinates);
    A_reduced = A_z(Eigen::all, coordinates);
    b_reduced = std::move(b_z);
    for (Eigen::Index i = 0; i < A_reduced.rows(); ++i) {
      if (A_reduced.row(i).norm() <= kRelativeRankTolerance && b_reduced(i) < -tol) {
        SetEmpty(out, dim);
        return;
      }
    }
    NormaliseRows(A_reduced, b_reduced, rows, kRelativeRankTolerance);
  }
  const Eigen::MatrixXd& A_y = reduce ? A_reduced : P.A();
  const Eigen::VectorXd& b_z = reduce ? b_reduced : P.b();
  const Eigen::Index core_dimension = A_y.cols();
  if (capabilities_.needs_interior_point && core_dimension > 0) {
    // No interior: re-enter with the implicit equalities as equalities.
    const HPolytope pointed(A_y, b_z);
    const InscribedBall ball = LargestInscribedBall(pointed);
    if (ball.status == LpStatus::kOptimal && ball.radius < -tol) {
      SetEmpty(out, dim);
      return;
    }
    const std::vector<int> implicit =
        ball.status == LpStatus::kOptimal && ball.radius <= tol ? ImplicitEqualities(pointed, tol) : std::vector<int>();
    if (!implicit.empty()) {
      std::vector<bool> is_implicit(P.num_inequalities(), false);
      for (const int i : implicit) is_implicit[reduce ? rows[i] : i] = true;
      std::vector<int> inequalities;
      std::vector<int> equalities;
      for (int i = 0; i < P.num_inequalities(); ++i) (is_implicit[i] ? equalities : inequalities).push_back(i);
      Eigen::MatrixXd C(P.num_equalities() + static_cast<Eigen::Index>(equalities.size()), dim);
      C << P.C(), P.A()(equalities, Eigen::all);
      Eigen::VectorXd d(C.rows());
      d << P.d(), P.b()(equalities);
      FillVRepresentation(HPolytope(P.A()(inequalities, Eigen::all), P.b()(inequalities), C, d), out);
      return;
    }
  }
  Eigen::MatrixXd Py;
  Eigen::MatrixXd Ry;
  std::optional<internal::CanonicalForm> core_form;
  if (core_dimension == 0) {
    Py = Eigen::MatrixXd::Zero(0, 1);
    Ry = Eigen::MatrixXd(0, 0);
  } else {
    CoreResult core = DoGenerators(A_y, b_z);
    out.diagnostics.exact_fallback = core.exact_fallback;
    out.diagnostics.message = core.message;
    if (core.status == ConversionStatus::kEmpty) {
      SetEmpty(out, dim);
      return;
    }
    if (core.status != ConversionStatus::kOk) {
      out.status = core.status;
      return;
    }
    Py = std::move(core.first);
    Ry = NormaliseColumns(std::move(core.rays));
    core_form = std::move(core.form);
    if (Py.cols() == 0) {
      out.status = ConversionStatus::kNumericalFailure;
      out.diagnostics.message += "the backend returned no point for a nonempty set";
      return;
    }
  }

  // Implicit equalities (rows tight at every generator) make the set
  // lower-dimensional: canonicalise within the affine hull of the generators.
  internal::CanonicalForm form;
  bool lower_dimensional = P.num_equalities() > 0;
  if (core_dimension > 0) {
    // dim = k − rank(implicit equalities), so without one the set is full.
    // A core that returns its form has checked this on its own incidence.
    bool implicit_equality = false;
    if (!core_form) {
      const Eigen::MatrixXd point_slack = (-A_y.lazyProduct(Py)).colwise() + b_z;
      const Eigen::MatrixXd ray_slack = -A_y.lazyProduct(Ry);
      for (Eigen::Index i = 0; i < A_y.rows() && !implicit_equality; ++i) {
        implicit_equality = point_slack.row(i).cwiseAbs().maxCoeff() <= tol &&
                            (Ry.cols() == 0 || ray_slack.row(i).cwiseAbs().maxCoeff() <= kRelativeIncidenceTolerance);
      }
    }
    if (!implicit_equality) {
      form = core_form ? std::move(*core_form) : internal::Canonicalise(A_y, b_z, Py, Ry, tol);
      ACTPOLY_DEMAND(form.incidence.num_facets() == static_cast<int>(form.facet_rows.size()));
    } else {
      lower_dimensional = true;
      const AffineHull hull_y = ComputeAffineHull(VPolytope(Py, Ry), kRelativeRankTolerance);
      Eigen::MatrixXd A_w = A_y * hull_y.basis;
      Eigen::VectorXd b_w = b_z - A_y * hull_y.point;
      std::vector<int> kept(A_w.rows());
      for (int i = 0; i < static_cast<int>(kept.size()); ++i) kept[i] = i;
      NormaliseRows(A_w, b_w, kept, kRelativeRankTolerance);
      const Eigen::MatrixXd Pw = hull_y.basis.transpose() * (Py.colwise() - hull_y.point);
      const Eigen::MatrixXd Rw = NormaliseColumns(hull_y.basis.transpose() * Ry);
      if (hull_y.dimension() == 0) {
        form.vertex_columns = {0};
      } else {
        form = internal::Canonicalise(A_w, b_w, Pw, Rw, tol);
        for (int& f : form.facet_rows) f = kept[f];
      }
    }
  } else {
    form.vertex_columns = {0};
  }

  // Back to x: points x0 + N Q y, rays N Q r, and the lines ± N L.
  // A core that returns its form lists every generator it returns, in order.
  const auto all_of = [](const std::vector<int>& columns, Eigen::Index n) {
    return static_cast<Eigen::Index>(columns.size()) == n &&
           (columns.empty() || columns.back() == static_cast<int>(n) - 1);
  };
  Eigen::MatrixXd vertices =
      all_of(form.vertex_columns, Py.cols()) ? std::move(Py) : Eigen::MatrixXd(Py(Eigen::all, form.vertex_columns));
  const Eigen::Index lines = L.cols();
  Eigen::MatrixXd rays(dim, static_cast<Eigen::Index>(form.ray_columns.size()) + 2 * lines);
  if (reduce) {
    const Eigen::MatrixXd NQ = N * Q;
    vertices = (NQ * vertices).colwise() + x0;
    rays << NQ * Ry(Eigen::all, form.ray_columns), N * L, -N * L;
    for (int& f : form.facet_rows) f = rows[f];
  } else if (all_of(form.ray_columns, Ry.cols())) {
    rays = std::move(Ry);
  } else {
    rays = Ry(Eigen::all, form.ray_columns);
  }
  const std::vector<int>& facet_rows = form.facet_rows;
  out.v_rep = VPolytope(std::move(vertices), std::move(rays));
  Eigen::MatrixXd C(0, dim);
  Eigen::VectorXd d(0);
  if (lower_dimensional) {
    const AffineHull hull_x = ComputeAffineHull(*out.v_rep, kRelativeRankTolerance);
    C = hull_x.C;
    d = hull_x.d;
  }
  out.h_rep = HPolytope(P.A()(facet_rows, Eigen::all), P.b()(facet_rows), C, d);
  out.incidence =
      WithLines(std::move(form.incidence), static_cast<int>(form.ray_columns.size()), static_cast<int>(2 * lines));
  out.status = out.v_rep->num_rays() > 0 ? ConversionStatus::kUnbounded : ConversionStatus::kOk;

  const double violation = MaxViolation(P, out.v_rep->vertices(), out.v_rep->rays(), scale);
  out.diagnostics.verified = violation <= kRelativeVerificationTolerance * scale;
  if (!out.diagnostics.verified) {
    out.status = ConversionStatus::kVerificationFailed;
    out.diagnostics.message += (out.diagnostics.message.empty() ? "" : "; ") +
                               std::string("an output generator violates an input constraint by ") +
                               FormatScientific(violation);
  }
}

}  // namespace actpoly
