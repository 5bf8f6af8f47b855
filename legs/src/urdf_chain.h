#pragma once

// A URDF leg's KDL chain: what UrdfLeg computes with, and what its tests
// compare against KDL's own solvers.

#include <Eigen/Core>
#include <cstdint>
#include <kdl/chain.hpp>
#include <string>
#include <vector>

#include "actpoly/legs/urdf_leg.h"

namespace actpoly {

struct UrdfLeg::Chain {
  std::uint64_t id = 0;  // never reused: tells a workspace which chain it was made for
  KDL::Chain kdl;
  std::vector<std::string> joint_names;
  Eigen::VectorXd q_min, q_max, tau_min, tau_max, qd_max;
  double mass = 0.0;
};

}  // namespace actpoly
