#pragma once

#include <ostream>
#include <string>

namespace actpoly::cli {

/** What `actpoly force-map` was asked. */
struct ForceMapRequest {
  std::string scenario;      ///< the stance (docs/scenario.md), with a robot and its mass
  std::string leg;           ///< the leg whose foot moves
  std::string force;         ///< its largest normal force, as a heat map (.png/.svg)
  std::string margin;        ///< the stance margin, as a heat map (.png/.svg; empty: none)
  double half_width = 0.25;  ///< m, of the grid around the leg's foot, in x and z
  int cells = 61;            ///< per side
};

/** `actpoly force-map`: the leg's foot moved over a grid in its x–z plane,
 * the figures written when all succeeded, a summary on `out`. Returns the
 * exit code.
 * @throws std::invalid_argument for bad input (exit code 2 in main). */
int RunForceMap(const ForceMapRequest& request, std::ostream& out);

}  // namespace actpoly::cli
