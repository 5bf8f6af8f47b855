#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "actpoly/geometry/dual_simplex.h"
#include "actpoly/geometry/h_polytope.h"
#include "actpoly/geometry/linear_program.h"
#include "actpoly/wrench/stance.h"

namespace actpoly {

using Wrench = Eigen::Matrix<double, 6, 1>;

/** The default gravity vector g⃗ (m/s², base frame, z up). */
inline const Eigen::Vector3d kDefaultGravity(0.0, 0.0, -9.81);

/** The default characteristic length L (m) that scales moments for margins:
 * a wrench is compared as [f ; m/L]. 1 m leaves moments as they are. */
inline constexpr double kDefaultCharacteristicLength = 1.0;

/** The wrench the contacts must produce about O for a robot of mass m (kg)
 * with its CoM at c (m), gravity g⃗, CoM acceleration a and angular-momentum
 * rate L̇ (DESIGN.md §1):
 *   w_req = [ m(a − g⃗) ; (c − o) × m(a − g⃗) + L̇ ].
 * @throws std::invalid_argument for a non-finite argument or m ≤ 0. */
Wrench RequiredWrench(double mass, const Eigen::Vector3d& p_WCoM, const Eigen::Vector3d& p_WO,
                      const Eigen::Vector3d& gravity = kDefaultGravity,
                      const Eigen::Vector3d& acceleration = Eigen::Vector3d::Zero(),
                      const Eigen::Vector3d& angular_momentum_rate = Eigen::Vector3d::Zero());

/** Whether each column of W (6 × n wrenches) satisfies every inequality and
 * equality of P within tol: one matrix product for the batch. */
std::vector<bool> ContainsBatch(const HPolytope& P, const Eigen::Ref<const Eigen::MatrixXd>& W, double tol);

/** The margin of a wrench in an H-rep (DESIGN.md §1). */
struct WrenchMargin {
  /** min_j (b_j − a_jᵀw)/‖a_j‖ in the scaled metric [f ; m/L]: the distance
   * to the boundary (N), positive inside, negative outside; −∞ when w
   * violates an equality of a lower-dimensional set by more than tol. */
  double margin = 0.0;
  int closest_facet = -1;            ///< the row j attaining it
  double characteristic_length = 0;  ///< the L used
};

/** @throws std::invalid_argument for L ≤ 0 or a polytope not in R⁶. */
WrenchMargin Margin(const HPolytope& P, const Wrench& w, double characteristic_length = kDefaultCharacteristicLength,
                    double tol = 1e-9);

/** The largest s ≥ 0 with s·d ∈ P ("how much more can I push along d"):
 * +∞ when the ray stays inside, −1 when 0 ∉ P. */
double MaxScaling(const HPolytope& P, const Wrench& d, double tol = 1e-9);

/** What limits a contact at a wrench: the rows of its force set that are
 * tight, by kind. */
struct BindingLimits {
  std::string contact;
  int torque_limits = 0;    ///< tight actuation (joint-torque) rows
  int friction_faces = 0;   ///< tight friction-cone rows (faces and normal-force bounds)
};

/**
 * The contact limits that bind on facet `row` of the FWP of `stance`: for
 * each contact, the face of F_i maximising G_iᵀa (a the facet's normal),
 * and which of F_i's actuation and friction rows hold with equality on it.
 */
std::vector<BindingLimits> BindingLimitsOnFacet(const Stance& stance, const Eigen::Ref<const Wrench>& a);

/** The rows of P_i ∩ C_i of every contact (the LP's constraints), stacked
 * block-diagonally: A (m × 3L), b (m), and the wrench map [G_1 … G_L];
 * lower ≤ f ≤ upper the bounding box of each contact's set (padded by a
 * relative 1e-9; ±∞ where the set is unbounded, e.g. friction only). */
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
  LiftedContainment Contains(const Wrench& w, double tol = 1e-9);

  int last_iterations() const { return lp_.iterations(); }  ///< pivots of the last solve

 private:
  LiftedLp(const LiftedSystem& system, double slack_cap);

  int num_contacts_;
  Eigen::VectorXd b_, c_;
  double b_scale_;
  DualSimplex lp_;
};

/** LiftedLp(stance, slack_cap).Contains(w, tol): one query, a cold start. */
LiftedContainment ContainsLifted(const Stance& stance, const Wrench& w, double tol = 1e-9, double slack_cap = 1.0);

}  // namespace actpoly
