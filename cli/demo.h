#pragma once

#include <ostream>
#include <string>

namespace actpoly::cli {

/** The built-in HyQ stance: per-contact sets, AWP/FWP/CWC with their checks
 * against an independent route, the feasible, support and actuation regions
 * by both routes, a table of CoM wrench queries, and the regions figure
 * written to `figure_path`. Returns the process exit code. */
int RunDemo(const std::string& figure_path, const std::string& backend_name, std::ostream& out);

}  // namespace actpoly::cli
