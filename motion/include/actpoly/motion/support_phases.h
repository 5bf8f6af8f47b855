#pragma once

// A motion's support phases and the CoM region of each, for its top view.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "actpoly/motion/trajectory.h"
#include "actpoly/wrench/feasible_region.h"

namespace actpoly {

/** A run of samples with the same feet on the ground at the same places. */
struct SupportPhase {
  std::size_t first = 0, last = 0;  ///< its samples' indices
  std::vector<std::string> legs;
  Eigen::Matrix2Xd feet;  ///< world (x, y) of its feet (m)
  /** The static feasible region at its middle sample — that sample's joint
   * angles, base pose and CoM height (base frame), RegionByPreimage of the
   * stance — its vertices put into the world by that sample's base pose
   * (x, y; m). Status kFailed, with why, when the sample was not set up. */
  Region feasible;
};

/**
 * The support phases of `samples` as `verdict` (CheckTrajectory's, same
 * options) checked them, each with its feasible region: what the CoM path
 * should stay over when the motion is slow.
 */
std::vector<SupportPhase> SupportPhases(const Robot& robot, const std::vector<TrajectorySample>& samples,
                                        const TrajectoryVerdict& verdict, const TrajectoryOptions& options);

}  // namespace actpoly
