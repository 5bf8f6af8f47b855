#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

namespace actpoly::cli {

/** What `actpoly sample` was asked. */
struct SampleRequest {
  std::string spec;                    ///< the sampling spec (docs/scale.md)
  std::string output;                  ///< the HDF5 file to write
  std::optional<std::uint64_t> count;  ///< overrides the spec's
  std::optional<std::uint64_t> seed;   ///< overrides the spec's
  std::uint64_t first = 0;             ///< the first stance's index
  int threads = 1;
  bool quiet = false;     ///< no progress line on stderr
  bool progress = false;  ///< a progress line also when stderr is not a terminal
};

/** `actpoly sample`: stances drawn from the spec's distribution, labelled on
 * `threads` threads and written to the HDF5 file whole (nothing on error); a
 * summary on `out`. Returns the exit code.
 * @throws std::invalid_argument for bad input (exit code 2 in main). */
int RunSample(const SampleRequest& request, std::ostream& out);

}  // namespace actpoly::cli
