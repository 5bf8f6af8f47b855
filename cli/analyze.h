#pragma once

#include <optional>
#include <ostream>
#include <string>

namespace actpoly::cli {

/** What `actpoly analyze` and `actpoly check` were asked. */
struct AnalyzeRequest {
  std::string scenario;                ///< the scenario file
  std::string result;                  ///< RESULT.json to write (analyze; empty: none)
  std::string plot;                    ///< regions figure (.png/.svg; empty: none)
  std::string force_plots;             ///< per-leg force polytope figures PREFIX<leg>.png (empty: none)
  std::optional<std::string> backend;  ///< overrides the scenario's
  bool quiet = false;                  ///< no progress line on stderr
  bool progress = false;               ///< a progress line also when stderr is not a terminal
};

/** `actpoly analyze`: everything, RESULT.json and the figure, written only
 * when all succeeded; a summary on `out`. Returns the exit code.
 * @throws std::invalid_argument for bad input (exit code 2 in main). */
int RunAnalyze(const AnalyzeRequest& request, std::ostream& out);

/** `actpoly check`: the queries only, as a table on `out`. */
int RunCheck(const AnalyzeRequest& request, std::ostream& out);

}  // namespace actpoly::cli
