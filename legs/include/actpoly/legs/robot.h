#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "actpoly/legs/leg_model.h"

namespace actpoly {

/**
 * A legged robot: named legs sharing one base frame W (x forward, y left,
 * z up), and the total mass used for the CoM wrench (kg; 0 if unknown).
 * Legs are shared, immutable models.
 */
class Robot {
 public:
  /** @throws std::invalid_argument for duplicate or empty leg names, null
   * legs, or a negative or non-finite mass. */
  Robot(std::string name, std::vector<std::shared_ptr<const LegModel>> legs, double mass);

  const std::string& name() const { return name_; }
  double mass() const { return mass_; }
  int num_legs() const { return static_cast<int>(legs_.size()); }
  const std::vector<std::shared_ptr<const LegModel>>& legs() const { return legs_; }

  /** The leg called `name`.
   * @throws std::invalid_argument listing the robot's legs when there is none. */
  const LegModel& leg(std::string_view name) const;

 private:
  std::string name_;
  std::vector<std::shared_ptr<const LegModel>> legs_;
  double mass_;
};

/** Torque limits of one leg: τ_min ≤ τ ≤ τ_max per joint (N·m). */
struct TorqueLimits {
  Eigen::VectorXd tau_min, tau_max;
};

/** `robot` with the legs named in `limits` given those torque limits
 * (LegModel::WithTorqueLimits), the other legs shared as they are.
 * @throws std::invalid_argument for a leg the robot does not have (listing
 * its legs), or limits that LegModel::WithTorqueLimits refuses. */
Robot WithTorqueLimits(const Robot& robot, const std::map<std::string, TorqueLimits>& limits);

/** HyQ (IIT): legs LF, RF, LH, RH (analytic HyQLeg models) with the given
 * (HAA, HFE, KFE) torque limits, and its published mass of 85 kg. */
Robot MakeHyQ(const Eigen::Vector3d& tau_limit);

}  // namespace actpoly
