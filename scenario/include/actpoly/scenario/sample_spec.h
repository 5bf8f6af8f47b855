#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "actpoly/batch/stance_sampler.h"
#include "actpoly/legs/robot.h"
#include "actpoly/motion/stance_check.h"

namespace actpoly {

/** A sampling spec (docs/scale.md): the robot and its limits as in a
 * scenario file, the stance distribution, and how many stances. */
struct SampleSpec {
  std::string source;  ///< the file, for messages
  std::shared_ptr<const Robot> robot;
  std::string robot_json;          ///< the robot as written back
  std::string torque_limits_json;  ///< the spec's "torque_limits", when it has them
  StanceDistribution distribution;
  StanceCheckOptions options;
  std::uint64_t count = 0;
};

/** The largest spec file read. */
inline constexpr std::size_t kMaxSampleSpecBytes = std::size_t{1} << 20;

/**
 * Reads a sampling spec: unknown keys, sizes, ranges and finiteness checked,
 * each error naming the file, the JSON path and the value.
 * @throws std::invalid_argument for bad input.
 */
SampleSpec ParseSampleSpec(const std::string& json_text, const std::string& source, const std::string& directory = ".");
SampleSpec LoadSampleSpec(const std::string& path);

/** The spec with every default written out (what a dataset stores with its
 * rows, and what ParseSampleSpec reads back to the same spec). */
std::string SampleSpecJson(const SampleSpec& spec);

}  // namespace actpoly
