#pragma once

#include <string>

#include "actpoly/motion/trajectory.h"
#include "actpoly/plot/scene_view.h"
#include "actpoly/scenario/trajectory_file.h"

namespace actpoly {

/**
 * The 3-D scene of a checked motion (docs/view.md), world frame, m: still,
 * the CoM path, every foot placement, and each support phase's feasible
 * region on the plane of its CoM height (SupportPhases); per sample a
 * frame with the base, the legs down drawn by their links (LegModel::
 * LinkPoints at the sample's joint angles) from it, each one's feasible
 * force set F at its foot (at those joint angles, static), the contact forces that realise the sample's wrench as arrows from the feet
 * at the same scale (the largest F 0.25 m across; the legend gives N per
 * m), and the CoM and the base, the CoM green when the sample is feasible
 * and both red when it is not, captioned with its margin and binding limit
 * or why it fails.
 */
SceneView TrajectoryScene(const TrajectoryFile& file, const TrajectoryVerdict& verdict);

/** The scene of a scenario file (StanceScene of its analysis) or of a
 * trajectory file (TrajectoryScene of its check) — a trajectory when the
 * file's JSON has `samples` — as `actpoly view` draws it.
 * @throws std::invalid_argument as the file's loader and check. */
SceneView FileScene(const std::string& path);

}  // namespace actpoly
