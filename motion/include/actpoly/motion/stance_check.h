#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/robot.h"
#include "actpoly/wrench/friction_cone.h"
#include "actpoly/wrench/lifted_lp.h"
#include "actpoly/wrench/required_wrench.h"
#include "actpoly/wrench/robot_stance.h"

namespace actpoly {

/** What a stance must hold: the robot's mass and gravity (world frame), the
 * feet's friction, and what to compute beyond the lifted LP. */
struct StanceCheckOptions {
  double mass = 0.0;                          ///< kg
  Eigen::Vector3d gravity = kDefaultGravity;  ///< world frame
  FrictionCone friction;                      ///< its normal in the world frame
  bool include_leg_gravity = true;
  /** Also the exact FWP margin (the structured Minkowski sum's H-rep and
   * Margin, docs/design.md §4): SampleVerdict::exact_margin. */
  bool exact_margin = false;
  /** Also each contact's largest normal force (a small LP per contact):
   * SampleVerdict::max_normal_force. */
  bool max_normal_force = false;
};

/** The limits that bind at the lifted LP's optimum: every row whose slack
 * is within this much of the least (relative to max(1, |least slack|), the
 * slacks in N) — ties the rounding of one build would break otherwise. */
inline constexpr double kBindingTolerance = 1e-6;

/** With no foot in contact (a flight phase) a stance is feasible when the
 * wrench its CoM's motion needs is zero within this fraction of the weight
 * m‖g⃗‖: a force of at most kFlightTolerance·m‖g⃗‖ (N) and a moment about the
 * base origin of at most kFlightTolerance·m‖g⃗‖·1 m (N·m). For HyQ, 0.83 N
 * and 0.83 N·m: the CoM's acceleration within 0.01 m/s² of g⃗. */
inline constexpr double kFlightTolerance = 1e-3;

/** One stance's (or one motion sample's) verdict. `margin` is the largest
 * slack (N) that every torque and friction row of every contact keeps at
 * once (the lifted LP with an unbounded slack): positive inside, negative by
 * how much the worst row must give; −∞ when no forces within the boxes of
 * the legs' actuation polytopes (ContactSets::box) make the wrench, or the
 * stance could not be set up (then `reason` says why); +∞ in a flight phase
 * whose CoM falls freely (no limit applies). */
struct SampleVerdict {
  double t = 0.0;  ///< the sample's time (0 for a stance)
  bool feasible = false;
  double margin = 0.0;
  /** Every limit that sets the margin (within kBindingTolerance), named for
   * a person and joined by ", ": by contact in the stance's order, and
   * within a contact its joints' torque limits (by joint, minimum first),
   * then its friction faces, then its normal-force bounds (Limit's order).
   * A contact that would have to pull
   * (f·n < 0) is named so, "LF would have to pull (f_n = −7.04 N)", instead
   * of by its friction faces. */
  std::string binding;
  std::string reason;                    ///< why the stance is infeasible, when it is
  std::vector<std::string> contacts;     ///< the legs in contact
  std::vector<Eigen::Vector3d> forces;   ///< per contact, base frame (N), when the LP solved
  std::vector<Eigen::VectorXd> torques;  ///< per contact, τ = h − Jᵀ f (N·m), when the LP solved
  std::vector<Eigen::VectorXd> q, qd;    ///< per contact, the joint angles and speeds used
  /** Per contact, the largest force along its normal that its feasible set
   * F = P ∩ C allows (N; 0 when F is empty, ∞ when F is unbounded along
   * the normal), when StanceCheckOptions::max_normal_force and the contacts
   * were set up. */
  std::vector<double> max_normal_force;
  /** Margin(FWP, w) in N when StanceCheckOptions::exact_margin (NaN when the
   * FWP could not be formed, −∞ when the stance could not be set up). */
  std::optional<double> exact_margin;
};

/** The FWP the last exact margin was taken from and what it was the FWP of
 * (every contact's limit rows and wrench map): a stance equal to the last
 * reuses its FWP instead of summing it again. */
struct ExactMarginCache {
  Eigen::VectorXd key;
  std::optional<HPolytope> fwp;  ///< empty when that FWP could not be formed
  int computed = 0;              ///< FWPs summed so far
};

/** What a caller checking stance after stance (a motion's samples) keeps
 * between calls: the last exact margin's FWP, the storage of the legs'
 * kinematics and of the lifted system, and the last lifted LP, whose
 * optimal basis starts the next stance's solve when it has the same shape
 * (LiftedLp::Update). Verdicts then depend on the stances checked before,
 * within rounding: a caller that needs each stance's answer alone, bit for
 * bit (batches split over threads), passes none. */
struct StanceCheckWorkspace {
  ExactMarginCache exact;
  std::vector<LegKinematics> kinematics;
  LiftedSystem system;
  std::optional<LiftedLp> lp;
};

/**
 * The verdict of one stance about the base origin: each foot of `feet`
 * (base frame; by inverse kinematics, or at given joint angles with their
 * speeds and accelerations for a moving leg) becomes a contact with its
 * force sets (MakeLegContact, friction in the base frame, the legs' own
 * gravity torques under R_WBᵀ options.gravity when
 * options.include_leg_gravity: R_WB is the base's orientation in the frame
 * options.gravity is given in, the identity when that is the base frame),
 * then the lifted
 * LP decides whether forces within every limit make the wrench `w` (about
 * the base origin, base frame), with the largest common slack, the limit
 * that binds, the forces and the torques τ = h − Jᵀ f that realise them.
 * With no foot in contact (a flight phase) the stance is feasible exactly
 * when w is zero within kFlightTolerance, its margin then +∞ (no limit
 * applies), else −∞ with the force and moment the motion would need.
 * Converts no set when every leg's P is a parallelepiped (MakeLiftedSystem
 * of the contacts), except for options.exact_margin. Never throws for a
 * stance that cannot be set up (a foot out of reach): the
 * verdict says why. `workspace` (when given) carries the FWP and the LP's
 * basis to the next stance.
 */
SampleVerdict CheckStance(const Robot& robot, const std::vector<FootContact>& feet, const Wrench& w,
                          const FrictionCone& friction, const Eigen::Matrix3d& R_WB, const StanceCheckOptions& options,
                          const ConversionBackend& dd, StanceCheckWorkspace* workspace = nullptr);

}  // namespace actpoly
