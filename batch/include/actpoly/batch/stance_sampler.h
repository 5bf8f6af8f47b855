#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "actpoly/batch/stance_batch.h"

namespace actpoly {

/** A uniform range [min, max] (min = max: a constant). */
struct UniformRange {
  double min = 0.0, max = 0.0;
};

/**
 * Where sampled stances come from (world frame, the base at the origin):
 *   p_WF = nominal_F + U(−foot_box, foot_box)   per foot and axis,
 *   p_WCoM = com_nominal + U(−com_box, com_box), per axis,
 *   R_WB = Rz(0) Ry(pitch) Rx(roll), roll and pitch uniform in their ranges,
 *   μ and the torque-limit factor uniform in theirs.
 * A foot drawn beyond its leg's reach gives a stance whose verdict says so.
 */
struct StanceDistribution {
  std::vector<std::pair<std::string, Eigen::Vector3d>> nominal_feet;  ///< (leg, nominal p_WF), m
  Eigen::Vector3d foot_box = Eigen::Vector3d::Zero();                 ///< half-widths, m
  Eigen::Vector3d com_nominal = Eigen::Vector3d::Zero();              ///< m
  Eigen::Vector3d com_box = Eigen::Vector3d::Zero();                  ///< half-widths, m
  UniformRange roll, pitch;                                           ///< rad
  UniformRange mu{0.8, 0.8};
  UniformRange torque_scale{1.0, 1.0};
  std::uint64_t seed = 0;
};

/** Stance `index` of the distribution. Counter-based: its numbers are a
 * hash of (seed, index, draw) — SplitMix64's finaliser — so stance i is the
 * same on any machine, thread count or shard, with no generator state.
 * @throws std::invalid_argument for a negative box or an inverted range
 * (naming it). */
StanceCase SampleStance(const StanceDistribution& distribution, std::uint64_t index);

/** The uniform double in [0, 1) of draw `draw` of stance `index` (53 bits). */
double CounterUniform(std::uint64_t seed, std::uint64_t index, std::uint64_t draw);

}  // namespace actpoly
