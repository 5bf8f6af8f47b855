#include "checks.h"

#include <Eigen/LU>
#include <algorithm>
#include <sstream>

#include "actpoly/geometry/linear_program.h"
#include "actpoly/geometry/tolerances.h"
#include "cases.h"

namespace actpoly::testing {
namespace {

// Rank of the columns of M, with a tolerance relative to `scale`.
int Rank(const Eigen::MatrixXd& M, double scale) {
  if (M.cols() == 0 || M.rows() == 0) return 0;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(M / scale);
  lu.setThreshold(1e-8);
  return static_cast<int>(lu.rank());
}

// max uᵀx over conv(V) + cone(R): +inf when a ray ascends, −inf when empty.
double Support(const VPolytope& P, const Eigen::VectorXd& u, double tol) {
  if (P.IsEmpty()) return -std::numeric_limits<double>::infinity();
  if (P.num_rays() > 0 && (u.transpose() * P.rays()).maxCoeff() > tol) return std::numeric_limits<double>::infinity();
  return (u.transpose() * P.vertices()).maxCoeff();
}

double Support(const HPolytope& P, const Eigen::VectorXd& u) {
  const SupportResult s = P.Support(u);
  switch (s.status) {
    case SupportStatus::kFinite:
      return s.value;
    case SupportStatus::kUnbounded:
      return std::numeric_limits<double>::infinity();
    case SupportStatus::kEmpty:
      return -std::numeric_limits<double>::infinity();
    case SupportStatus::kFailed:
      break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

::testing::AssertionResult CheckPair(const HPolytope& H, const VPolytope& V, const Incidence& incidence,
                                     const HPolytope& h_for_support, const VPolytope& v_for_support, unsigned seed,
                                     int directions) {
  const int dim = H.ambient_dimension();
  const double scale = std::max({DataScale(V.vertices()), DataScale(H.b()), 1e-300});
  const double tol = 1e-7 * scale;
  // Validity: the output generators satisfy the output inequalities.
  for (Eigen::Index j = 0; j < V.num_vertices(); ++j) {
    if (!H.Contains(V.vertices().col(j), tol)) {
      return ::testing::AssertionFailure() << "vertex " << j << " violates the H-rep";
    }
  }
  for (Eigen::Index j = 0; j < V.num_rays(); ++j) {
    if (H.num_inequalities() > 0 && (H.A() * V.rays().col(j)).maxCoeff() > 1e-7) {
      return ::testing::AssertionFailure() << "ray " << j << " leaves the H-rep";
    }
  }
  // Incidence as reported agrees with incidence as computed: a reported pair
  // is within tol, an unreported one is not exactly on (1e-12). Between the
  // two lies the band of near-degenerate vertices where floating point can
  // decide either way; the tightness checks below still apply.
  const auto reported = [](const std::vector<int>& list, int j) {
    return std::binary_search(list.begin(), list.end(), j);
  };
  const double sure_off = 1e-12 * scale;
  if (incidence.num_facets() != H.num_inequalities()) {
    return ::testing::AssertionFailure() << "incidence lists " << incidence.num_facets() << " facets, H-rep has "
                                         << H.num_inequalities();
  }
  const int set_dim = V.IsEmpty() ? -1 : dim - H.num_equalities();
  for (int f = 0; f < H.num_inequalities(); ++f) {
    for (int j = 0; j < V.num_vertices(); ++j) {
      const double slack = std::abs(H.b()(f) - H.A().row(f).dot(V.vertices().col(j)));
      if (reported(incidence.facet_vertices[f], j) ? slack > tol : slack <= sure_off) {
        return ::testing::AssertionFailure() << "facet " << f << ", vertex " << j << ": reported incidence "
                                             << reported(incidence.facet_vertices[f], j) << " but slack " << slack;
      }
    }
    for (int j = 0; j < V.num_rays(); ++j) {
      const double slack = std::abs(H.A().row(f).dot(V.rays().col(j)));
      if (reported(incidence.facet_rays[f], j) ? slack > 1e-7 : slack <= 1e-12) {
        return ::testing::AssertionFailure() << "facet " << f << ", ray " << j << ": reported incidence "
                                             << reported(incidence.facet_rays[f], j) << " but slack " << slack;
      }
    }
    // Tightness: the generators reported on a facet of a k-dim set span
    // exactly k dimensions (homogeneously). The reported ones, checked
    // above to be within tol: a band of its own would also take in
    // generators just off the facet (a near-coplanar neighbour a few 1e-9
    // away) and raise the rank of a right facet.
    const std::vector<int>& on_vertices = incidence.facet_vertices[f];
    static const std::vector<int> kNoRays;
    const std::vector<int>& on_rays =
        static_cast<size_t>(f) < incidence.facet_rays.size() ? incidence.facet_rays[f] : kNoRays;
    Eigen::MatrixXd homogeneous(dim + 1, static_cast<Eigen::Index>(on_vertices.size() + on_rays.size()));
    Eigen::Index column = 0;
    for (const int j : on_vertices) homogeneous.col(column++) << scale, V.vertices().col(j);
    for (const int j : on_rays) homogeneous.col(column++) << 0.0, scale * V.rays().col(j);
    if (Rank(homogeneous, scale) != set_dim) {
      return ::testing::AssertionFailure()
             << "facet " << f << " holds generators of rank " << Rank(homogeneous, scale) << ", not " << set_dim;
    }
  }
  // Tightness: a vertex of a pointed set is cut out by its tight rows and
  // the equalities (rank = ambient dimension).
  const bool pointed = [&] {
    Eigen::MatrixXd all(H.num_inequalities() + H.num_equalities(), dim);
    all << H.A(), H.C();
    return Rank(all.transpose(), 1.0) == dim;
  }();
  if (pointed) {
    for (int j = 0; j < V.num_vertices(); ++j) {
      Eigen::MatrixXd rows(dim, 0);
      for (int f = 0; f < H.num_inequalities(); ++f) {
        if (std::abs(H.b()(f) - H.A().row(f).dot(V.vertices().col(j))) <= tol) {
          rows.conservativeResize(dim, rows.cols() + 1);
          rows.col(rows.cols() - 1) = H.A().row(f).transpose();
        }
      }
      Eigen::MatrixXd with_equalities(dim, rows.cols() + H.num_equalities());
      with_equalities << rows, H.C().transpose();
      if (Rank(with_equalities, 1.0) != dim) {
        return ::testing::AssertionFailure() << "vertex " << j << " is not cut out by its tight rows";
      }
    }
  }
  // Completeness: the support functions of the two descriptions agree.
  RandomDirections draw(seed);
  for (int trial = 0; trial < directions; ++trial) {
    const Eigen::VectorXd u = draw.Next(dim);
    const double from_h = Support(h_for_support, u);
    const double from_v = Support(v_for_support, u, 1e-9);
    const bool same = (std::isinf(from_h) && from_h == from_v) || std::abs(from_h - from_v) <= 1e-6 * scale;
    if (!same) {
      return ::testing::AssertionFailure() << "support functions differ in direction " << u.transpose() << ": H gives "
                                           << from_h << ", V gives " << from_v;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace

::testing::AssertionResult IsCorrectHRepresentation(const VPolytope& P, const Conversion& result, unsigned seed,
                                                    int directions) {
  if (!result.h_rep || !result.v_rep) return ::testing::AssertionFailure() << "no result";
  // Validity against the input: every input point and ray satisfies the output.
  const double tol = 1e-7 * std::max(DataScale(P.vertices()), 1e-300);
  for (Eigen::Index j = 0; j < P.num_vertices(); ++j) {
    if (!result.h_rep->Contains(P.vertices().col(j), tol)) {
      return ::testing::AssertionFailure() << "input point " << j << " violates the output H-rep";
    }
  }
  for (Eigen::Index j = 0; j < P.num_rays(); ++j) {
    if (result.h_rep->num_inequalities() > 0 && (result.h_rep->A() * P.rays().col(j)).maxCoeff() > 1e-7) {
      return ::testing::AssertionFailure() << "input ray " << j << " leaves the output H-rep";
    }
  }
  // The output pair, and completeness of the output H-rep against the input.
  return CheckPair(*result.h_rep, *result.v_rep, result.incidence, *result.h_rep, P, seed, directions);
}

::testing::AssertionResult IsCorrectVRepresentation(const HPolytope& P, const Conversion& result, unsigned seed,
                                                    int directions) {
  if (!result.h_rep || !result.v_rep) return ::testing::AssertionFailure() << "no result";
  // The output generators against the input inequalities' support function.
  for (Eigen::Index j = 0; j < result.v_rep->num_vertices(); ++j) {
    if (!P.Contains(result.v_rep->vertices().col(j), 1e-7 * std::max(DataScale(P.b()), 1.0))) {
      return ::testing::AssertionFailure() << "vertex " << j << " violates the input";
    }
  }
  return CheckPair(*result.h_rep, *result.v_rep, result.incidence, P, *result.v_rep, seed, directions);
}

::testing::AssertionResult IsValidAndSupported(const HPolytope& H, const VPolytope& points, unsigned seed,
                                               int directions) {
  const Eigen::MatrixXd& V = points.vertices();
  const double scale = DataScale(V);
  for (Eigen::Index c = 0; c < V.cols(); ++c) {
    const double worst = (H.A() * V.col(c) - H.b()).maxCoeff();
    if (worst > 1e-9 * scale) return ::testing::AssertionFailure() << "point " << c << " violates a row by " << worst;
  }
  RandomDirections draw(seed);
  for (int trial = 0; trial < directions; ++trial) {
    const Eigen::VectorXd u = draw.Next(V.rows());
    Eigen::Index best = 0;
    (u.transpose() * V).maxCoeff(&best);
    const Eigen::VectorXd slack = H.A() * V.col(best) - H.b();
    std::vector<Eigen::Index> tight;
    for (Eigen::Index r = 0; r < slack.size(); ++r) {
      if (slack[r] > -1e-9 * scale) tight.push_back(r);
    }
    // u = Σ λ_r a_r with λ ≥ 0 over the tight rows (and any multiple of the
    // equalities' rows).
    const Eigen::Index k = static_cast<Eigen::Index>(tight.size()), e = H.num_equalities();
    Eigen::MatrixXd C(u.size(), k + 2 * e);
    for (Eigen::Index c = 0; c < k; ++c) C.col(c) = H.A().row(tight[c]).transpose();
    if (e > 0) {
      C.middleCols(k, e) = H.C().transpose();
      C.rightCols(e) = -H.C().transpose();
    }
    const Eigen::Index n = C.cols();
    const LinearProgramResult lp = SolveLinearProgram(Eigen::VectorXd::Zero(n), -Eigen::MatrixXd::Identity(n, n),
                                                      Eigen::VectorXd::Zero(n), C, u, 1e-9);
    if (lp.status != LpStatus::kOptimal) {
      return ::testing::AssertionFailure() << "in direction " << u.transpose() << " the points' maximiser (column "
                                           << best << ") is not optimal on the H-rep (" << k << " rows tight)";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace actpoly::testing
