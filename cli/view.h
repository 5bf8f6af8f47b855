#pragma once

#include <ostream>
#include <string>

namespace actpoly::cli {

/** What `actpoly view` was asked. */
struct ViewRequest {
  std::string scenario;  ///< the scenario or trajectory file (docs/scenario.md, docs/trajectory.md)
  std::string page;      ///< the HTML file to write
  std::string three_js;  ///< the folder with three.js (Debian's libjs-three by default)
};

/** `actpoly view`: the scenario analysed, or the motion checked, and drawn
 * as a self-contained 3-D page (docs/view.md). Returns the exit code.
 * @throws std::invalid_argument for bad input (exit code 2 in main). */
int RunView(const ViewRequest& request, std::ostream& out);

}  // namespace actpoly::cli
