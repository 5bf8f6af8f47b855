#include "actpoly/wrench/feasibility.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/operations.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

void CheckSixDimensional(const HPolytope& P) {
  if (P.ambient_dimension() != 6) {
    throw std::invalid_argument("a wrench polytope lives in R^6, not R^" + std::to_string(P.ambient_dimension()));
  }
}

// Whether row a (unit) of an H-rep is one of the rows of Q (unit rows).
bool IsRowOf(const Eigen::Ref<const Eigen::RowVector3d>& a, double b, const HPolytope& Q, double tol) {
  for (int j = 0; j < Q.num_inequalities(); ++j) {
    if ((Q.A().row(j) - a).norm() <= 1e-9 && std::abs(Q.b()[j] - b) <= tol) return true;
  }
  return false;
}

// The bounding box of a converted set, padded by a relative 1e-9 against the
// rounding of its vertices; ±∞ when it is unbounded or failed. An
// empty set gets the box {0}: its rows then make the LP infeasible anyway.
void BoundingBox(const Conversion& set, Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (set.status == ConversionStatus::kEmpty) {
    lower.setZero();
    upper.setZero();
    return;
  }
  if (set.status != ConversionStatus::kOk || !set.v_rep || set.v_rep->rays().cols() > 0 ||
      set.v_rep->num_vertices() == 0) {
    lower.setConstant(-kInf);
    upper.setConstant(kInf);
    return;
  }
  const Eigen::MatrixXd& V = set.v_rep->vertices();
  const double pad = 1e-9 * std::max(1.0, V.cwiseAbs().maxCoeff());
  lower = V.rowwise().minCoeff().array() - pad;
  upper = V.rowwise().maxCoeff().array() + pad;
}

}  // namespace

Wrench RequiredWrench(double mass, const Eigen::Vector3d& p_WCoM, const Eigen::Vector3d& p_WO,
                      const Eigen::Vector3d& gravity, const Eigen::Vector3d& acceleration,
                      const Eigen::Vector3d& angular_momentum_rate) {
  if (!std::isfinite(mass) || mass <= 0.0) {
    std::ostringstream message;
    message << "mass = " << mass << " kg must be finite and positive";
    throw std::invalid_argument(message.str());
  }
  internal::CheckFinite("p_WCoM", p_WCoM);
  internal::CheckFinite("p_WO", p_WO);
  internal::CheckFinite("gravity", gravity);
  internal::CheckFinite("acceleration", acceleration);
  internal::CheckFinite("angular_momentum_rate", angular_momentum_rate);
  const Eigen::Vector3d force = mass * (acceleration - gravity);
  Wrench w;
  w << force, (p_WCoM - p_WO).cross(force) + angular_momentum_rate;
  return w;
}

std::vector<bool> ContainsBatch(const HPolytope& P, const Eigen::Ref<const Eigen::MatrixXd>& W, double tol) {
  internal::CheckSize("W", W.rows(), W.cols(), P.ambient_dimension(), -1);
  internal::CheckTolerance("tol", tol);
  std::vector<bool> inside(W.cols(), true);
  // In blocks of wrenches, so that the slack matrix stays in cache and is
  // allocated once.
  constexpr Eigen::Index kBlock = 32;
  Eigen::MatrixXd slack(P.num_inequalities(), kBlock), residual(P.num_equalities(), kBlock);
  for (Eigen::Index start = 0; start < W.cols(); start += kBlock) {
    const Eigen::Index n = std::min(kBlock, W.cols() - start);
    if (P.num_inequalities() > 0) {
      slack.leftCols(n).noalias() = P.A() * W.middleCols(start, n);
      for (Eigen::Index j = 0; j < n; ++j) inside[start + j] = (slack.col(j) - P.b()).maxCoeff() <= tol;
    }
    if (P.num_equalities() > 0) {
      residual.leftCols(n).noalias() = P.C() * W.middleCols(start, n);
      for (Eigen::Index j = 0; j < n; ++j) {
        inside[start + j] = inside[start + j] && (residual.col(j) - P.d()).cwiseAbs().maxCoeff() <= tol;
      }
    }
  }
  return inside;
}

WrenchMargin Margin(const HPolytope& P, const Wrench& w, double characteristic_length, double tol) {
  CheckSixDimensional(P);
  if (!std::isfinite(characteristic_length) || characteristic_length <= 0.0) {
    std::ostringstream message;
    message << "characteristic_length = " << characteristic_length << " m must be finite and positive";
    throw std::invalid_argument(message.str());
  }
  internal::CheckFinite("w", w);
  WrenchMargin result;
  result.characteristic_length = characteristic_length;
  if (P.num_equalities() > 0 && (P.C() * w - P.d()).cwiseAbs().maxCoeff() > tol) {
    result.margin = -std::numeric_limits<double>::infinity();
    return result;
  }
  // In the scaled coordinates w' = [f ; m/L] a row a·w ≤ b reads
  // [a_f ; L a_m]·w' ≤ b: its distance divides by that row's length.
  const Eigen::VectorXd lengths = (P.A().leftCols<3>().rowwise().squaredNorm() +
                                   characteristic_length * characteristic_length *
                                       P.A().rightCols<3>().rowwise().squaredNorm())
                                      .cwiseSqrt();
  const Eigen::VectorXd distances = (P.b() - P.A() * w).cwiseQuotient(lengths);
  result.margin = std::numeric_limits<double>::infinity();
  if (distances.size() > 0) {
    Eigen::Index row = 0;
    result.margin = distances.minCoeff(&row);
    result.closest_facet = static_cast<int>(row);
  }
  return result;
}

double MaxScaling(const HPolytope& P, const Wrench& d, double tol) {
  CheckSixDimensional(P);
  internal::CheckFinite("d", d);
  const Wrench zero = Wrench::Zero();
  if (!P.Contains(zero, tol)) return -1.0;
  if (P.num_equalities() > 0 && (P.C() * d).cwiseAbs().maxCoeff() > tol) return 0.0;
  double s = std::numeric_limits<double>::infinity();
  for (int j = 0; j < P.num_inequalities(); ++j) {
    const double rate = P.A().row(j).dot(d);
    if (rate > 0.0) s = std::min(s, std::max(P.b()[j], 0.0) / rate);
  }
  return s;
}

std::vector<BindingLimits> BindingLimitsOnFacet(const Stance& stance, const Eigen::Ref<const Wrench>& a) {
  internal::CheckFinite("a", a);
  std::vector<BindingLimits> result;
  for (int i = 0; i < stance.num_contacts(); ++i) {
    const ContactSets& c = stance.contacts()[i];
    BindingLimits limits{c.name, 0, 0};
    if (c.feasible.status != ConversionStatus::kOk) {
      result.push_back(limits);
      continue;
    }
    const Eigen::Vector3d u = stance.G(i).transpose() * a;
    const Eigen::MatrixXd& V = c.feasible.v_rep->vertices();
    const Eigen::RowVectorXd heights = u.transpose() * V;
    const double top = heights.maxCoeff();
    const double tol = kRelativeIncidenceTolerance * std::max(1.0, V.cwiseAbs().maxCoeff()) * std::max(1.0, u.norm());
    const HPolytope& F = *c.feasible.h_rep;
    const HPolytope actuation = c.actuation.h_rep ? *c.actuation.h_rep : HPolytope::MakeEmpty(3);
    for (int row = 0; row < F.num_inequalities(); ++row) {
      bool tight = true;
      for (Eigen::Index v = 0; v < V.cols() && tight; ++v) {
        if (heights[v] >= top - tol) tight = std::abs(F.b()[row] - F.A().row(row).dot(V.col(v))) <= 1e-7 * (1.0 + std::abs(F.b()[row]));
      }
      if (!tight) continue;
      const double row_tol = 1e-7 * (1.0 + std::abs(F.b()[row]));
      if (IsRowOf(F.A().row(row), F.b()[row], c.cone, row_tol)) {
        ++limits.friction_faces;
      } else if (IsRowOf(F.A().row(row), F.b()[row], actuation, row_tol)) {
        ++limits.torque_limits;
      }
    }
    result.push_back(limits);
  }
  return result;
}

LiftedSystem MakeLiftedSystem(const Stance& stance, ContactLimits limits) {
  const int L = stance.num_contacts();
  std::vector<HPolytope> sets;
  Eigen::Index rows = 0;
  for (int i = 0; i < L; ++i) {
    const ContactSets& c = stance.contacts()[i];
    const HPolytope& actuation = *c.actuation.h_rep;
    switch (limits) {
      case ContactLimits::kFrictionAndActuation:
        // F's irredundant H-rep when the stance has it: fewer rows per solve.
        sets.push_back(c.feasible.status == ConversionStatus::kOk ? *c.feasible.h_rep : Intersection(actuation, c.cone));
        break;
      case ContactLimits::kFrictionOnly: sets.push_back(c.cone); break;
      case ContactLimits::kActuationOnly: sets.push_back(actuation); break;
    }
    rows += sets.back().num_inequalities() + 2 * sets.back().num_equalities();
  }
  LiftedSystem system;
  system.A = Eigen::MatrixXd::Zero(rows, 3 * L);
  system.b = Eigen::VectorXd::Zero(rows);
  system.G = Eigen::MatrixXd::Zero(6, 3 * L);
  system.lower.resize(3 * L);
  system.upper.resize(3 * L);
  Eigen::Index row = 0;
  for (int i = 0; i < L; ++i) {
    const HPolytope& S = sets[i];
    const ContactSets& c = stance.contacts()[i];
    if (limits == ContactLimits::kFrictionOnly) {
      system.lower.segment<3>(3 * i).setConstant(-std::numeric_limits<double>::infinity());
      system.upper.segment<3>(3 * i).setConstant(std::numeric_limits<double>::infinity());
    } else {
      BoundingBox(limits == ContactLimits::kActuationOnly ? c.actuation : c.feasible,
                  system.lower.segment<3>(3 * i), system.upper.segment<3>(3 * i));
    }
    system.first_row.push_back(static_cast<int>(row));
    system.A.block(row, 3 * i, S.num_inequalities(), 3) = S.A();
    system.b.segment(row, S.num_inequalities()) = S.b();
    row += S.num_inequalities();
    // Equalities (a lower-dimensional P_i) as two inequalities each.
    for (int e = 0; e < S.num_equalities(); ++e) {
      system.A.block(row, 3 * i, 1, 3) = S.C().row(e);
      system.b[row++] = S.d()[e];
      system.A.block(row, 3 * i, 1, 3) = -S.C().row(e);
      system.b[row++] = -S.d()[e];
    }
    system.G.middleCols(3 * i, 3) = stance.G(i);
  }
  return system;
}

namespace {

// The (f, t) form of the lifted system: rows A f + t·1 ≤ b, G f = w.
Eigen::MatrixXd WithSlackColumn(const Eigen::MatrixXd& A) {
  Eigen::MatrixXd A_t(A.rows(), A.cols() + 1);
  A_t << A, Eigen::VectorXd::Ones(A.rows());
  return A_t;
}

Eigen::MatrixXd WithZeroColumn(const Eigen::MatrixXd& G) {
  Eigen::MatrixXd G_t = Eigen::MatrixXd::Zero(G.rows(), G.cols() + 1);
  G_t.leftCols(G.cols()) = G;
  return G_t;
}

Eigen::VectorXd Appended(const Eigen::VectorXd& v, double last) {
  Eigen::VectorXd out(v.size() + 1);
  out << v, last;
  return out;
}

double CheckedSlackCap(double slack_cap) {
  if (!(slack_cap > 0.0) || !std::isfinite(slack_cap)) {
    throw std::invalid_argument("slack_cap must be finite and > 0, got " + std::to_string(slack_cap));
  }
  return slack_cap;
}

}  // namespace

LiftedLp::LiftedLp(const Stance& stance, double slack_cap) : LiftedLp(MakeLiftedSystem(stance), slack_cap) {}

LiftedLp::LiftedLp(const LiftedSystem& system, double slack_cap)
    : num_contacts_(static_cast<int>(system.G.cols() / 3)),
      b_(system.b),
      c_(Eigen::VectorXd::Unit(system.A.cols() + 1, system.A.cols())),
      b_scale_(std::max(1.0, system.b.size() > 0 ? system.b.cwiseAbs().maxCoeff() : 0.0)),
      lp_(WithSlackColumn(system.A), WithZeroColumn(system.G),
          Appended(system.lower, -std::numeric_limits<double>::infinity()),
          Appended(system.upper, CheckedSlackCap(slack_cap))) {}

LiftedContainment LiftedLp::Contains(const Wrench& w, double tol) {
  internal::CheckFinite("w", w);
  internal::CheckTolerance("tol", tol);
  const LinearProgramResult lp = lp_.Maximise(c_, b_, w, tol);
  LiftedContainment result;
  result.status = lp.status;
  if (lp.status != LpStatus::kOptimal) return result;
  result.slack = lp.x[3 * num_contacts_];
  result.feasible = result.slack >= -tol * b_scale_;
  for (int i = 0; i < num_contacts_; ++i) result.forces.push_back(lp.x.segment<3>(3 * i));
  return result;
}

LiftedContainment ContainsLifted(const Stance& stance, const Wrench& w, double tol, double slack_cap) {
  return LiftedLp(stance, slack_cap).Contains(w, tol);
}

}  // namespace actpoly
