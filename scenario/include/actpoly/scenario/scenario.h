#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "actpoly/legs/robot.h"
#include "actpoly/wrench/feasibility.h"
#include "actpoly/wrench/friction_cone.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/stance.h"

namespace actpoly {

/** One contact of a scenario (docs/scenario.md): a robot's leg placed by
 * its foot position (IK) or its joint angles, or — without a robot — a
 * contact point with its Jacobian and torque limits given directly. */
struct ScenarioContact {
  std::string leg;                                        ///< the robot's leg, or a name
  std::optional<Eigen::Vector3d> position;                ///< foot / contact point, base frame (m)
  std::optional<Eigen::VectorXd> joint_positions;         ///< q (rad), instead of IK
  std::optional<Eigen::MatrixXd> jacobian;                ///< 3 × n, without a robot
  std::optional<Eigen::VectorXd> torque_min, torque_max;  ///< override, or without a robot
  std::optional<Eigen::VectorXd> gravity_torques;         ///< without a robot (default 0)
  FrictionCone friction;                                  ///< with the scenario's defaults filled in
};

/** What a scenario asks. */
struct ScenarioQueries {
  std::vector<Wrench> wrenches;                ///< [f; m about the reference point]
  std::vector<Eigen::Vector3d> com_positions;  ///< static CoM queries (need the mass)
  std::optional<double> region_height;         ///< feasible/support/actuation regions at this CoM height
  bool optimise_stance = false;
};

/** A stance described by a scenario file, with every default filled in. */
struct Scenario {
  std::string source;                  ///< the file, for messages
  std::shared_ptr<const Robot> robot;  ///< null when the contacts give Jacobians
  /** The "robot" value as JSON text ("\"hyq\"", or the URDF object with
   * its path made absolute), for ScenarioJson; empty without a robot. */
  std::string robot_json;
  std::optional<double> mass;  ///< kg; required by CoM queries and regions
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity = kDefaultGravity;
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();  ///< o
  bool include_leg_gravity = true;
  std::string backend = "dd";
  std::vector<ScenarioContact> contacts;
  ScenarioQueries queries;
};

/** The largest scenario file read, and the deepest nesting of its JSON: a
 * scenario is a few kilobytes, nested four or five levels. */
inline constexpr std::size_t kMaxScenarioBytes = 64u << 20;
inline constexpr int kMaxScenarioDepth = 32;

/** Parses scenario JSON (docs/scenario.md). A URDF path is read relative to
 * `directory`.
 * @throws std::invalid_argument "SOURCE: PATH: what" for malformed JSON
 * (also a NUL byte, nesting deeper than kMaxScenarioDepth, a number beyond
 * the double range), an unknown or missing key (PATH is its JSON path, e.g.
 * contacts[1].mu), a wrong type or size, or a value out of range
 * (non-finite, μ ≤ 0, cone_edges outside [3, FrictionCone::kMaxEdges], …). */
Scenario ParseScenario(const std::string& json_text, const std::string& source, const std::string& directory = ".");

/** ParseScenario of a file. @throws std::invalid_argument if it cannot be
 * read or is larger than kMaxScenarioBytes. */
Scenario LoadScenario(const std::string& path);

/**
 * The scenario as a scenario file with every default written out: what
 * ParseScenario reads back to the same stance and queries. Torque limits are
 * written per contact (the robot's own when not overridden), so a top-level
 * torque_limits list is not needed; a URDF path is absolute.
 */
std::string ScenarioJson(const Scenario& scenario);

/** Validates `json_text` as ParseScenario does (relative URDF paths against
 * the file's folder), then writes it to `path`.
 * @throws std::invalid_argument for an invalid scenario (nothing is written)
 *   or a file that cannot be written. */
void SaveScenario(const std::string& json_text, const std::string& path);

/** One resolved contact: the joint angles (empty without a robot), the
 * Jacobian and gravity torques used, and the Contact for a Stance. */
struct ResolvedContact {
  Contact contact;
  Eigen::VectorXd q;
  Eigen::MatrixXd jacobian;
};

/** The scenario's contacts: IK (or the given q) and the Jacobians, and each
 * actuation H-rep τ_min ≤ g − Jᵀ f ≤ τ_max.
 * @throws std::invalid_argument naming the contact for an unknown leg, an
 * unreachable foot or joint angles outside the limits. */
std::vector<ResolvedContact> ResolveContacts(const Scenario& scenario);

/** A robot's contact of the scenario as a foot (position or joint angles,
 * friction and torque overrides): what MakeLegContact and the stance
 * optimiser take. */
FootContact FootOf(const ScenarioContact& contact);

}  // namespace actpoly
