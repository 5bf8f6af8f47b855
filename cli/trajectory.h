#pragma once

#include <ostream>
#include <string>

namespace actpoly::cli {

/** What `actpoly trajectory` was asked. */
struct TrajectoryRequest {
  std::string trajectory;  ///< the trajectory file (docs/trajectory.md)
  std::string result;      ///< RESULT.json to write (empty: none)
  std::string plot;        ///< the margin figure (.png/.svg; empty: none)
  std::string top_view;    ///< the CoM path over each support phase's region (.png/.svg; empty: none)
  bool exact = false;      ///< also each sample's exact FWP margin
  bool quiet = false;      ///< no progress line on stderr
  bool progress = false;   ///< a progress line also when stderr is not a terminal
};

/** `actpoly trajectory`: every sample checked, RESULT.json written when all
 * succeeded, a summary on `out` (when the motion first fails and why, the
 * least margin). Returns the exit code.
 * @throws std::invalid_argument for bad input (exit code 2 in main). */
int RunTrajectory(const TrajectoryRequest& request, std::ostream& out);

}  // namespace actpoly::cli
