#pragma once

// Which limit of a contact's force set a row is, named for a person.

#include <Eigen/Core>
#include <string>

#include "actpoly/legs/leg_model.h"
#include "actpoly/wrench/stance.h"

namespace actpoly::internal {

/** The limit that row `row` of contact c's limits (ContactSets::limits: P's
 * rows, then C's) is, for a leg with foot Jacobian J: "RH joint 2 torque at
 * its maximum" (a row ∓J_jᵀ f ≤ …), "LF friction face 3" (a face of the
 * cone), "LF normal force at its minimum" (the cone's f_min or f_max).
 * Joints are named by the URDF when the leg comes from one. */
std::string NameLimit(const LegModel& leg, const ContactSets& c, const Eigen::Matrix<double, 3, Eigen::Dynamic>& J,
                      int row);

}  // namespace actpoly::internal
