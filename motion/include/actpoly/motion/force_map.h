#pragma once

// How foot placement affects what a leg can push (the seed's question): a
// leg's largest normal force, and the stance margin, over a grid of its foot
// positions.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "actpoly/motion/stance_check.h"

namespace actpoly {

/** A square grid of foot positions in the vertical plane x–z (base frame)
 * through `centre`, the leg's nominal foot. */
struct ForceMapGrid {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< m
  double half_width = 0.3;                           ///< m, in x and in z
  int cells = 61;                                    ///< per side
};

/** Per cell (row: z, column: x), NaN where IK puts no foot there within the
 * joint limits: the leg's largest force along its contact normal within
 * F = P ∩ C (N), and the stance's lifted-LP margin with its foot there
 * (N; −∞ where no forces make the wrench). */
struct ForceMap {
  Eigen::VectorXd x, z;  ///< cell centres (m)
  Eigen::MatrixXd max_normal_force, margin;
};

/**
 * The force map of `leg`: `feet` (the stance, base frame; the leg among
 * them) with that leg's foot moved to each cell of `grid`, each a
 * CheckStance of the static wrench `w`.
 * @throws std::invalid_argument when `leg` is not among `feet`, for a grid
 * of fewer than 2 or more than 1001 cells a side or a half-width not > 0,
 * and as CheckStance.
 */
ForceMap LegForceMap(const Robot& robot, const std::string& leg, const std::vector<FootContact>& feet, const Wrench& w,
                     const FrictionCone& friction, const ForceMapGrid& grid, const StanceCheckOptions& options,
                     const ConversionBackend& dd);

}  // namespace actpoly
