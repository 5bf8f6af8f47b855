#pragma once

// The lifted LP: is a wrench feasible, and by which contact forces
// (docs/design.md §4).

#include <Eigen/Core>
#include <optional>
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
 * lower ≤ f ≤ upper each contact's ContactSets::box (P's bounding box, F's
 * when P is unbounded; ±∞ for friction only). */
struct LiftedSystem {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::MatrixXd G;
  Eigen::VectorXd lower, upper;
  std::vector<int> first_row;  ///< contact i's rows start here
  /** Where contact i's rows end (one past its last). */
  Eigen::Index EndRow(std::size_t i) const { return i + 1 < first_row.size() ? first_row[i + 1] : A.rows(); }
};

/** The lifted system of `stance` with actuation rows, friction rows or both. */
enum class ContactLimits { kFrictionAndActuation, kFrictionOnly, kActuationOnly };
LiftedSystem MakeLiftedSystem(const Stance& stance, ContactLimits limits = ContactLimits::kFrictionAndActuation);

/** The same system as MakeLiftedSystem(Stance(contacts, p_WO, backend)),
 * bit for bit, without converting any set, written into `system` (its
 * storage reused) — when every contact's P is a parallelepiped
 * (ParallelepipedBox: three-joint legs away from their singularities);
 * false otherwise (`system` then unspecified: build the Stance). The
 * per-sample path of motion checks.
 * @throws std::invalid_argument as the Stance constructor. */
bool MakeLiftedSystem(const std::vector<Contact>& contacts, const Eigen::Vector3d& p_WO, LiftedSystem& system);

/** The lifted LP "∃ f_i ∈ F_i with Σ G_i f_i = w" (docs/design.md §4). */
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
 * (docs/design.md §4): variables f_1…f_L and a slack t; rows A_i f_i + t ≤ b_i
 * (A_i the unit rows of P_i ∩ C_i); f_i within ContactSets::box;
 * t ≤ slack_cap; Σ G_i f_i = w; maximise t. w is feasible iff t* ≥ −tol.
 * Solved by geometry's DualSimplex: each solve starts from the previous
 * optimal basis, which stays dual feasible because only w changes.
 */
class LiftedLp {
 public:
  /** @throws std::invalid_argument for slack_cap ≤ 0 or non-finite. */
  explicit LiftedLp(const Stance& stance, double slack_cap = 1.0);
  /** The LP of a lifted system (MakeLiftedSystem).
   * @throws std::invalid_argument as above. */
  LiftedLp(const LiftedSystem& system, double slack_cap);

  /** Whether `system` has this LP's shape (as many contacts and rows), so
   * that Update applies. */
  bool Fits(const LiftedSystem& system) const;
  /** The LP of `system` instead, of the same shape: the last optimal basis
   * starts its next solve (DualSimplex::Update), which for the slowly
   * drifting rows of a motion's samples takes a few pivots instead of a
   * cold start's dozens. The answers are those of a fresh LiftedLp up to
   * rounding, and the same forces where the optimum is unique.
   * @throws std::invalid_argument when !Fits(system), and as above. */
  void Update(const LiftedSystem& system, double slack_cap);

  /** Whether w ∈ FWP, with contact forces realising it.
   * @throws std::invalid_argument for a non-finite w or tol. */
  LiftedContainment Contains(const Wrench& w, double tol = kRelativeQueryTolerance);

  int last_iterations() const { return lp_.iterations(); }  ///< pivots of the last solve

 private:
  int num_contacts_;
  Eigen::VectorXd b_, c_;
  double b_scale_;
  DualSimplex lp_;
  // Update's scratch: the (f, t) form's matrices and bounds.
  Eigen::MatrixXd A_t_, G_t_;
  Eigen::VectorXd lower_t_, upper_t_;
};

/** LiftedLp(stance, slack_cap).Contains(w, tol): one query, a cold start. */
LiftedContainment ContainsLifted(const Stance& stance, const Wrench& w, double tol = kRelativeQueryTolerance,
                                 double slack_cap = 1.0);

}  // namespace actpoly
