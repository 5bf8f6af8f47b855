#pragma once

// What the scenario and trajectory readers share: the document (with its
// size, NUL and nesting checks), the friction keys and the robot.

#include <memory>
#include <optional>
#include <string>

#include "actpoly/legs/robot.h"
#include "actpoly/wrench/friction_cone.h"
#include "json_node.h"

namespace actpoly::internal {

/** The JSON document of a file (`what` it is, for messages): no NUL bytes,
 * nested at most kMaxScenarioDepth levels, numbers within double range.
 * @throws std::invalid_argument naming the source. */
Json ParseDocument(const std::string& json_text, const std::string& source, const char* what);

/** The friction keys of a "friction" object or of a contact, over `cone`
 * (the defaults). */
FrictionCone ReadFriction(const Node& node, FrictionCone cone);

/** The robot of a scenario, trajectory or sampling spec — "hyq", or
 * {"urdf", "base", "feet"} relative to `directory` — with the file's
 * `torque_limits` on its legs when given: a list, the symmetric limits ±τ
 * of every joint of every leg (every leg with as many joints as the list
 * has entries, each > 0), or {leg: {"min": […], "max": […]}} for the legs
 * named. In *spec the robot's JSON as written back. Every error names the
 * file, the JSON path and the value. */
std::shared_ptr<const Robot> ReadRobot(const Node& node, const std::optional<Node>& torque_limits,
                                       const std::string& directory, std::string* spec);

}  // namespace actpoly::internal
