#pragma once

// The lifted LP: is a wrench feasible, and by which contact forces
// (DESIGN.md §4).

#include <Eigen/Core>
#include <vector>

#include "actpoly/geometry/dual_simplex.h"
#include "actpoly/geometry/linear_program.h"
#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/required_wrench.h"
#include "actpoly/wrench/stance.h"

namespace actpoly {

/** The rows of P_i ∩ C_i of every contact (ContactSets::limits: every
 * limit, redundant ones kept; the LP's constraints), stacked
 * block-diagonally: A (m × 3L), b (m), and the wrench map [G_1 … G_L];
 * lower ≤ f ≤ upper the bounding box of each contact's set (padded by a
 * relative kRelativeBoxPadding; ±∞ where the set is unbounded, e.g. friction only). */
struct LiftedSystem {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::MatrixXd G;
  Eigen::VectorXd lower, upper;
  std::vector<int> first_row;  ///< contact i's rows start here
};

/** The lifted system of `stance` with actuation rows, friction rows or both. */
enum class ContactLimits { kFrictionAndActuation, kFrictionOnly, kActuationOnly };
LiftedSystem MakeLiftedSystem(const Stance& stance, ContactLimits limits = ContactLimits::kFrictionAndActuation);

/** The lifted LP "∃ f_i ∈ F_i with Σ G_i f_i = w" (DESIGN.md §4). */
struct LiftedContainment {
  LpStatus status = LpStatus::kInfeasible;  ///< kOptimal: feasible
  bool feasible = false;
  /** Contact forces realising w (3 per contact, N), when feasible: chosen to
   * keep every limit as slack as possible (the LP maximises the smallest
   * slack, capped at `slack_cap`). */
  std::vector<Eigen::Vector3d> forces;
  double slack = 0.0;  ///< the smallest slack (N) of the returned forces' limits
};

/**
 * The lifted LP of a stance, set up once and solved for a stream of wrenches
 * (DESIGN.md §4): variables f_1…f_L and a slack t; rows A_i f_i + t ≤ b_i
 * (A_i the unit rows of P_i ∩ C_i); f_i within the bounding box of F_i;
 * t ≤ slack_cap; Σ G_i f_i = w; maximise t. w is feasible iff t* ≥ −tol.
 * Solved by geometry's DualSimplex: each solve starts from the previous
 * optimal basis, which stays dual feasible because only w changes.
 */
class LiftedLp {
 public:
  /** @throws std::invalid_argument for slack_cap ≤ 0 or non-finite. */
  explicit LiftedLp(const Stance& stance, double slack_cap = 1.0);

  /** Whether w ∈ FWP, with contact forces realising it.
   * @throws std::invalid_argument for a non-finite w or tol. */
  LiftedContainment Contains(const Wrench& w, double tol = kRelativeQueryTolerance);

  int last_iterations() const { return lp_.iterations(); }  ///< pivots of the last solve

 private:
  LiftedLp(const LiftedSystem& system, double slack_cap);

  int num_contacts_;
  Eigen::VectorXd b_, c_;
  double b_scale_;
  DualSimplex lp_;
};

/** LiftedLp(stance, slack_cap).Contains(w, tol): one query, a cold start. */
LiftedContainment ContainsLifted(const Stance& stance, const Wrench& w, double tol = kRelativeQueryTolerance, double slack_cap = 1.0);

}  // namespace actpoly
