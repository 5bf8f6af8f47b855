#pragma once

#include <memory>
#include <string>
#include <vector>

#include "actpoly/legs/robot.h"
#include "actpoly/motion/trajectory.h"

namespace actpoly {

/** A trajectory file (docs/trajectory.md): the robot and the limits, as in
 * a scenario file, and the samples. */
struct TrajectoryFile {
  std::string source;  ///< the file, for messages
  std::shared_ptr<const Robot> robot;
  TrajectoryOptions options;
  std::vector<TrajectorySample> samples;
};

/** The largest trajectory file read: a sample is a few hundred bytes. */
inline constexpr std::size_t kMaxTrajectoryBytes = std::size_t{256} << 20;

/**
 * Reads a trajectory file: unknown keys, sizes, finiteness and monotone
 * times checked, each error naming the file, the JSON path and the value.
 * @throws std::invalid_argument for bad input.
 */
TrajectoryFile ParseTrajectory(const std::string& json_text, const std::string& source,
                               const std::string& directory = ".");
TrajectoryFile LoadTrajectory(const std::string& path);

/** Whether the file at `path` is a JSON object with `samples` — a
 * trajectory, not a scenario. False for a file that is not JSON (its
 * loader then says why).
 * @throws std::invalid_argument when it cannot be read. */
bool IsTrajectoryFile(const std::string& path);

/** The verdict as the RESULT.json of `actpoly trajectory` (docs/trajectory.md). */
std::string TrajectoryVerdictJson(const TrajectoryFile& file, const TrajectoryVerdict& verdict);

}  // namespace actpoly
