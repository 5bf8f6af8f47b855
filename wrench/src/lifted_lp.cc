#include "actpoly/wrench/lifted_lp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One contact's part of the lifted system: its limits as one H-rep, or as
// two stacked (P's rows, then C's: Intersection's order).
struct LiftedPart {
  std::array<const HPolytope*, 2> rows;
  ForceBox box;
  Eigen::Matrix<double, 6, 3> G;
};

Eigen::Index NumRows(const HPolytope* S) { return S == nullptr ? 0 : S->num_inequalities() + 2 * S->num_equalities(); }

// The parts stacked into `system`, reusing its storage: rows
// block-diagonal (equalities as two inequalities each), boxes and wrench
// maps side by side.
void Stack(const std::vector<LiftedPart>& parts, LiftedSystem& system) {
  const int L = static_cast<int>(parts.size());
  Eigen::Index rows = 0;
  for (const LiftedPart& part : parts) rows += NumRows(part.rows[0]) + NumRows(part.rows[1]);
  system.A.setZero(rows, 3 * L);
  system.b.resize(rows);
  system.G.resize(6, 3 * L);
  system.lower.resize(3 * L);
  system.upper.resize(3 * L);
  system.first_row.clear();
  Eigen::Index row = 0;
  for (int i = 0; i < L; ++i) {
    system.lower.segment<3>(3 * i) = parts[i].box.lower;
    system.upper.segment<3>(3 * i) = parts[i].box.upper;
    system.first_row.push_back(static_cast<int>(row));
    for (const HPolytope* S : parts[i].rows) {
      if (S == nullptr) continue;
      system.A.block(row, 3 * i, S->num_inequalities(), 3) = S->A();
      system.b.segment(row, S->num_inequalities()) = S->b();
      row += S->num_inequalities();
      for (int e = 0; e < S->num_equalities(); ++e) {
        system.A.block(row, 3 * i, 1, 3) = S->C().row(e);
        system.b[row++] = S->d()[e];
        system.A.block(row, 3 * i, 1, 3) = -S->C().row(e);
        system.b[row++] = -S->d()[e];
      }
    }
    system.G.middleCols(3 * i, 3) = parts[i].G;
  }
}

bool Bounded(const Conversion& set) {
  return set.status == ConversionStatus::kEmpty ||
         (set.status == ConversionStatus::kOk && set.v_rep && set.v_rep->rays().cols() == 0);
}

}  // namespace

LiftedSystem MakeLiftedSystem(const Stance& stance, ContactLimits limits) {
  const ForceBox unbounded{Eigen::Vector3d::Constant(-kInf), Eigen::Vector3d::Constant(kInf)};
  std::vector<LiftedPart> parts;
  for (int i = 0; i < stance.num_contacts(); ++i) {
    const ContactSets& c = stance.contacts()[i];
    switch (limits) {
      case ContactLimits::kFrictionAndActuation:
        // Every limit, redundant ones kept: the slack t* is then the margin
        // of every torque and friction row, continuous in the stance.
        parts.push_back({{&c.limits, nullptr}, c.box, stance.G(i)});
        break;
      case ContactLimits::kFrictionOnly:
        parts.push_back({{&c.cone, nullptr}, unbounded, stance.G(i)});
        break;
      case ContactLimits::kActuationOnly:
        parts.push_back({{&*c.actuation.h_rep, nullptr}, Bounded(c.actuation) ? c.box : unbounded, stance.G(i)});
        break;
    }
  }
  LiftedSystem system;
  Stack(parts, system);
  return system;
}

bool MakeLiftedSystem(const std::vector<Contact>& contacts, const Eigen::Vector3d& p_WO, LiftedSystem& system) {
  if (contacts.empty()) throw std::invalid_argument("a stance needs at least one contact");
  internal::CheckFinite("p_WO", p_WO);
  // Contacts with the same friction cone (as a motion's usually are) share
  // its rows.
  std::vector<HPolytope> cones;
  cones.reserve(contacts.size());
  std::vector<LiftedPart> parts;
  parts.reserve(contacts.size());
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    ValidateContact(c);
    const std::optional<ForceBox> box = ParallelepipedBox(c.actuation);
    if (!box) return false;
    if (i == 0 || !(c.friction == contacts[i - 1].friction)) cones.push_back(c.friction.ToHPolytope());
    parts.push_back({{&c.actuation, &cones.back()}, *box, WrenchMap(c.p_WC, p_WO)});
  }
  Stack(parts, system);
  return true;
}

namespace {

// The (f, t) form of the lifted system: rows A f + t·1 ≤ b, G f = w; the
// bounds with t's appended. Written into the given matrices, their storage
// reused.
void WithSlackColumn(const LiftedSystem& system, double t_max, Eigen::MatrixXd& A_t, Eigen::MatrixXd& G_t,
                     Eigen::VectorXd& lower_t, Eigen::VectorXd& upper_t) {
  const Eigen::Index n = system.A.cols();
  A_t.resize(system.A.rows(), n + 1);
  A_t.leftCols(n) = system.A;
  A_t.col(n).setOnes();
  G_t.resize(system.G.rows(), n + 1);
  G_t.leftCols(n) = system.G;
  G_t.col(n).setZero();
  lower_t.resize(n + 1);
  lower_t << system.lower, -std::numeric_limits<double>::infinity();
  upper_t.resize(n + 1);
  upper_t << system.upper, t_max;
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

// The scale of the feasibility tolerance: max(1, ‖b‖∞).
double RhsScale(const Eigen::VectorXd& b) { return std::max(1.0, b.size() > 0 ? b.cwiseAbs().maxCoeff() : 0.0); }

// The solver of the (f, t) form.
DualSimplex MakeSlackLp(const LiftedSystem& system, double slack_cap) {
  Eigen::MatrixXd A_t, G_t;
  Eigen::VectorXd lower_t, upper_t;
  WithSlackColumn(system, SlackBound(system, slack_cap), A_t, G_t, lower_t, upper_t);
  return DualSimplex(std::move(A_t), std::move(G_t), std::move(lower_t), std::move(upper_t));
}

}  // namespace

LiftedLp::LiftedLp(const Stance& stance, double slack_cap) : LiftedLp(MakeLiftedSystem(stance), slack_cap) {}

LiftedLp::LiftedLp(const LiftedSystem& system, double slack_cap)
    : num_contacts_(static_cast<int>(system.G.cols() / 3)),
      b_(system.b),
      c_(Eigen::VectorXd::Unit(system.A.cols() + 1, system.A.cols())),
      b_scale_(RhsScale(system.b)),
      lp_(MakeSlackLp(system, slack_cap)) {}

bool LiftedLp::Fits(const LiftedSystem& system) const {
  return system.G.cols() == 3 * num_contacts_ && system.b.size() == b_.size();
}

void LiftedLp::Update(const LiftedSystem& system, double slack_cap) {
  if (!Fits(system)) {
    throw std::invalid_argument("LiftedLp::Update: the system has " + std::to_string(system.G.cols() / 3) +
                                " contacts and " + std::to_string(system.b.size()) + " rows, the LP " +
                                std::to_string(num_contacts_) + " and " + std::to_string(b_.size()));
  }
  b_ = system.b;
  b_scale_ = RhsScale(system.b);
  WithSlackColumn(system, SlackBound(system, slack_cap), A_t_, G_t_, lower_t_, upper_t_);
  lp_.Update(A_t_, G_t_, lower_t_, upper_t_);
}

LiftedContainment LiftedLp::Contains(const Wrench& w, double tol) {
  internal::CheckFinite("w", w);
  internal::CheckTolerance("tol", tol);
  const LinearProgramResult lp = lp_.Maximise(c_, b_, w, tol);
  LiftedContainment result;
  result.status = lp.status;
  if (lp.status != LpStatus::kOptimal) return result;
  result.slack = lp.x[3 * num_contacts_];
  result.feasible = result.slack >= -tol * b_scale_;
  result.forces.reserve(static_cast<std::size_t>(num_contacts_));
  for (int i = 0; i < num_contacts_; ++i) result.forces.push_back(lp.x.segment<3>(3 * i));
  return result;
}

LiftedContainment ContainsLifted(const Stance& stance, const Wrench& w, double tol, double slack_cap) {
  return LiftedLp(stance, slack_cap).Contains(w, tol);
}

}  // namespace actpoly
