#pragma once

// Which limit of a contact's force set a row is, named for a person.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "actpoly/legs/leg_model.h"
#include "actpoly/wrench/friction_cone.h"

namespace actpoly {

/** The joint names a leg's limits are named by: its URDF joints', or none
 * (then "joint j"). */
std::vector<std::string> JointNames(const LegModel& leg);

/** The limit of contact `contact` (friction cone `friction`, foot Jacobian
 * J) whose row has unit outward normal `a` (a row of ContactSets::limits or
 * of F's H-rep): "RH joint 2 torque at its maximum" (a row ∓J_jᵀ f ≤ …), "LF
 * friction face 3" (a face of the cone), "LF normal force at its minimum"
 * (the cone's f_min or f_max); "LF force limit" when none matches. */
std::string LimitName(const std::string& contact, const FrictionCone& friction,
                      const Eigen::Matrix<double, 3, Eigen::Dynamic>& J, const Eigen::Vector3d& a,
                      const std::vector<std::string>& joint_names = {});

}  // namespace actpoly
