#pragma once

#include "actpoly/backends/backend.h"
#include "actpoly/wrench/stance.h"

namespace actpoly::testing {

/** HyQ on its first `legs` feet of LF, RF, LH, RH near (±0.3, ±0.2, −0.5) m,
 * torque limits 50/100/100 N·m, μ = 0.8, k = 4 (inner), moments about the
 * base origin: the fixture of issue 5. */
Stance HyQStance(int legs, const ConversionBackend& backend, const FrictionCone& friction = FrictionCone{});

/** The feet of HyQStance. */
std::vector<Eigen::Vector3d> HyQFeet();

}  // namespace actpoly::testing
