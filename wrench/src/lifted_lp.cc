#include "actpoly/wrench/lifted_lp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

// The bounding box of a converted set, padded by kRelativeBoxPadding against the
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
  const double pad = kRelativeBoxPadding * std::max(1.0, V.cwiseAbs().maxCoeff());
  lower = V.rowwise().minCoeff().array() - pad;
  upper = V.rowwise().maxCoeff().array() + pad;
}

}  // namespace

LiftedSystem MakeLiftedSystem(const Stance& stance, ContactLimits limits) {
  const int L = stance.num_contacts();
  std::vector<HPolytope> sets;
  Eigen::Index rows = 0;
  for (int i = 0; i < L; ++i) {
    const ContactSets& c = stance.contacts()[i];
    const HPolytope& actuation = *c.actuation.h_rep;
    switch (limits) {
      case ContactLimits::kFrictionAndActuation:
        // Every limit, redundant ones kept: the slack t* is then the margin
        // of every torque and friction row, continuous in the stance.
        sets.push_back(c.limits);
        break;
      case ContactLimits::kFrictionOnly:
        sets.push_back(c.cone);
        break;
      case ContactLimits::kActuationOnly:
        sets.push_back(actuation);
        break;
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
      BoundingBox(limits == ContactLimits::kActuationOnly ? c.actuation : c.feasible, system.lower.segment<3>(3 * i),
                  system.upper.segment<3>(3 * i));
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

// The cap on t the LP uses: slack_cap, lowered to a bound of the system's
// own that no slack can pass — t ≤ b_r − a_r·f on every row, so t* is at
// most the inradius of each contact's set, below its box's largest
// half-width — when every box is finite. The answer is the same, min(t*,
// slack_cap); a needlessly large cap (1e9 for "unbounded") would only cost
// the dual simplex precision, its bound entering every basic value.
double SlackBound(const LiftedSystem& system, double slack_cap) {
  if (!(slack_cap > 0.0) || !std::isfinite(slack_cap)) {
    throw std::invalid_argument("slack_cap must be finite and > 0, got " + std::to_string(slack_cap));
  }
  if (system.lower.size() == 0 || !system.lower.allFinite() || !system.upper.allFinite()) return slack_cap;
  const double half_width = 0.5 * (system.upper - system.lower).maxCoeff();
  return std::min(slack_cap, 2.0 * half_width + 1.0);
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
          Appended(system.upper, SlackBound(system, slack_cap))) {}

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
