#pragma once

// The wrench a CoM motion requires (docs/design.md §1).

#include <Eigen/Core>

#include "actpoly/legs/leg_model.h"  // kDefaultGravity

namespace actpoly {

using Wrench = Eigen::Matrix<double, 6, 1>;

/** The default characteristic length L (m) that scales moments for margins:
 * a wrench is compared as [f ; m/L]. 1 m leaves moments as they are. */
inline constexpr double kDefaultCharacteristicLength = 1.0;

/** The wrench the contacts must produce about O for a robot of mass m (kg)
 * with its CoM at c (m), gravity g⃗, CoM acceleration a and angular-momentum
 * rate L̇ (docs/design.md §1):
 *   w_req = [ m(a − g⃗) ; (c − o) × m(a − g⃗) + L̇ ].
 * @throws std::invalid_argument for a non-finite argument or m ≤ 0. */
Wrench RequiredWrench(double mass, const Eigen::Vector3d& p_WCoM, const Eigen::Vector3d& p_WO,
                      const Eigen::Vector3d& gravity = kDefaultGravity,
                      const Eigen::Vector3d& acceleration = Eigen::Vector3d::Zero(),
                      const Eigen::Vector3d& angular_momentum_rate = Eigen::Vector3d::Zero());

}  // namespace actpoly
