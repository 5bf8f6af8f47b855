#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "actpoly/legs/robot.h"
#include "actpoly/legs/torque_speed.h"
#include "actpoly/motion/stance_check.h"

namespace actpoly {

/** One sample of a motion, in the world frame (m, s): the CoM, optionally
 * its acceleration and the angular-momentum rate about it (else the
 * acceleration by finite differences — central inside, and at the first and
 * last samples the second difference of the three nearest, zero for a
 * motion of two samples — and L̇ = 0), the base pose, and the
 * feet in contact with their world positions (the other legs swing and
 * take no force). */
struct TrajectorySample {
  double t = 0.0;
  Eigen::Vector3d p_WCoM = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> a_WCoM;
  Eigen::Vector3d angular_momentum_rate = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond R_WB = Eigen::Quaterniond::Identity();
  /** The base's twist (world frame: m/s, rad/s), when known: given at every
   * sample (ω defaulting to 0), the joint speeds come from it — a foot on the
   * ground does not move, so q̇ = J⁻¹ Rᵀ(−v_WB − ω × (p_WF − p_WB)) (least
   * squares for n ≠ 3) — and q̈ from their finite differences; else both by
   * finite differences of the joint angles. */
  std::optional<Eigen::Vector3d> v_WB, omega_WB;
  std::vector<std::pair<std::string, Eigen::Vector3d>> feet;  ///< (leg, p_WF) of each foot in contact
  /** Empty, or per foot of `feet` its joint angles when a whole-body
   * planner gives them (rad): no inverse kinematics for that leg, and its
   * p_WF must be where the angles put the foot (within 1 mm). */
  std::vector<std::optional<Eigen::VectorXd>> joint_positions;
};

/** How far (m) a foot's p_WF may be from where its given joint angles put it. */
inline constexpr double kGivenFootTolerance = 1e-3;

/** A stance's options, and whether the legs' own motion counts. */
struct TrajectoryOptions : StanceCheckOptions {
  /** The legs' M(q)q̈ + c(q, q̇) at q̇, q̈ by finite differences of the
   * joint angles (legs whose model has inertias; the others are static). */
  bool leg_dynamics = true;
  /** Per leg (by name), its joints' torque–speed curves: where the leg's
   * dynamics are counted, its torque limits are the curves' at its joint
   * speeds (MakeLegContact with FootContact::torque_speed). */
  std::map<std::string, std::vector<TorqueSpeedCurve>> torque_speed;
};

/** The whole motion's verdict. */
struct TrajectoryVerdict {
  std::vector<SampleVerdict> samples;
  std::optional<double> first_infeasible;  ///< the first infeasible sample's time
  std::string first_reason;                ///< and why (with the limit that bound the sample before)
  /** The least finite margin of the samples (N) and its sample's time; −∞
   * (at the first sample) when no sample has one. */
  double min_margin = 0.0, min_margin_time = 0.0;
  /** How many samples have no finite margin (no forces within the boxes
   * make their wrench, or they could not be set up). */
  int samples_without_margin = 0;
  std::vector<std::pair<double, double>> infeasible_intervals;  ///< [first, last] sample times of each run
  /** With exact_margin: the FWPs summed — one per change of stance, reused
   * over the samples where the contacts and their limits stay the same. */
  int fwp_computations = 0;
};

/**
 * Checks a motion sample by sample (docs/design.md §1 with the seed's Eq. 3): the
 * feet into the base frame, the joint angles as given or by inverse
 * kinematics (each leg's search starting from its angles at the sample
 * before, when it was down), q̇ from the base's twist (TrajectorySample::v_WB)
 * or, like q̈, by finite differences (central where both neighbours have the
 * leg in contact; at a contact's ends first-order one-sided q̇, and q̈ the
 * second difference of the contact's first or last three samples, 0 for a
 * contact of two), each leg's force set with h = M q̈ + c + g (or
 * g), the wrench the CoM motion requires about the base origin, and the
 * lifted LP's largest common slack. A joint beyond its speed limit
 * (LegModel::qd_max, a URDF's <limit velocity>) makes the sample infeasible
 * with that reason; every other sample is CheckStance's verdict, the LP
 * starting from the last sample's basis (StanceCheckWorkspace). A static
 * motion (nothing moves) gives, sample for sample, the stance analysis'
 * answers (within rounding).
 * @throws std::invalid_argument for no samples, times that do not increase,
 * a non-finite value, m ≤ 0, an unknown leg, or given joint angles of the
 * wrong size, outside the joint limits or away from their foot's p_WF
 * (naming the sample).
 */
TrajectoryVerdict CheckTrajectory(const Robot& robot, const std::vector<TrajectorySample>& samples,
                                  const TrajectoryOptions& options,
                                  const std::function<void(std::size_t done, std::size_t total)>& progress = nullptr);

}  // namespace actpoly
