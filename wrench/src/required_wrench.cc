#include "actpoly/wrench/required_wrench.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/validation.h"

namespace actpoly {

Wrench RequiredWrench(double mass, const Eigen::Vector3d& p_WCoM, const Eigen::Vector3d& p_WO,
                      const Eigen::Vector3d& gravity, const Eigen::Vector3d& acceleration,
                      const Eigen::Vector3d& angular_momentum_rate) {
  if (!std::isfinite(mass) || mass <= 0.0) {
    std::ostringstream message;
    message << "mass = " << mass << " kg must be finite and positive";
    throw std::invalid_argument(message.str());
  }
  internal::CheckFinite("p_WCoM", p_WCoM);
  internal::CheckFinite("p_WO", p_WO);
  internal::CheckFinite("gravity", gravity);
  internal::CheckFinite("acceleration", acceleration);
  internal::CheckFinite("angular_momentum_rate", angular_momentum_rate);
  const Eigen::Vector3d force = mass * (acceleration - gravity);
  Wrench w;
  w << force, (p_WCoM - p_WO).cross(force) + angular_momentum_rate;
  return w;
}

}  // namespace actpoly
