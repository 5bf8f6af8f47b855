#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "actpoly/legs/robot.h"
#include "actpoly/motion/stance_check.h"
#include "actpoly/motion/trajectory.h"

namespace actpoly {

/** One stance of a batch, in the world frame (m, rad): the CoM, the base
 * pose, the feet in contact, and what varies from stance to stance besides:
 * the friction coefficient of every foot and a factor on every joint's
 * torque limits. */
struct StanceCase {
  Eigen::Vector3d p_WCoM = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond R_WB = Eigen::Quaterniond::Identity();
  std::vector<std::pair<std::string, Eigen::Vector3d>> feet;  ///< (leg, p_WF)
  double mu = 0.8;                                            ///< replaces StanceCheckOptions::friction's
  double torque_scale = 1.0;                                  ///< τ_min, τ_max of every joint times this (> 0)
};

/** How a batch is split over threads. Results do not depend on either. */
struct BatchOptions {
  int threads = 1;         ///< 1: the calling thread alone; more: a oneTBB arena of that many
  std::size_t chunk = 64;  ///< stances per task (CheckTrajectories: one motion per task)
  /** Called as chunks finish (done, total), one call at a time (under a
   * lock when threads > 1), from whichever thread finished the chunk. */
  std::function<void(std::size_t done, std::size_t total)> progress;
};

/**
 * Each stance's verdict (CheckStance about the base origin, in the base
 * frame): feasible, the lifted LP's margin and binding limit, each leg's
 * largest normal force (always, whatever options.max_normal_force), and
 * with options.exact_margin the FWP's margin.
 * Stances are independent — inverse kinematics starts from each leg's
 * default seed — so the verdicts are the same, bit for bit, whatever the
 * thread count and chunk size.
 * @throws std::invalid_argument naming the stance for a non-finite value,
 * μ ≤ 0 or torque_scale ≤ 0, or an unknown leg; for mass ≤ 0, threads < 1
 * or chunk < 1.
 */
std::vector<SampleVerdict> LabelStances(const Robot& robot, const std::vector<StanceCase>& stances,
                                        const StanceCheckOptions& options, const BatchOptions& batch = {});

/** CheckTrajectory on each motion, the motions spread over the threads (each
 * one's samples in order, as alone): the same verdicts whatever the split. */
std::vector<TrajectoryVerdict> CheckTrajectories(const Robot& robot,
                                                 const std::vector<std::vector<TrajectorySample>>& motions,
                                                 const TrajectoryOptions& options, const BatchOptions& batch = {});

}  // namespace actpoly
