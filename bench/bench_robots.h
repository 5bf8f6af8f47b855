#pragma once

// The robots the benchmarks run on, built once per benchmark binary.

#include <string>

#include "actpoly/legs/robot.h"

namespace actpoly::bench {

/** "hyq": the analytic HyQ (default torque limits); "urdf_hyq": robots/hyq.urdf
 * with its four legs from trunk to the feet. */
const Robot& BenchRobot(const std::string& name);

}  // namespace actpoly::bench
