#pragma once

#include "actpoly/plot/scene_view.h"
#include "actpoly/scenario/analysis.h"
#include "actpoly/scenario/scenario.h"

namespace actpoly {

/**
 * The 3-D scene of an analysed scenario (docs/view.md), world frame, m: each
 * foot with its friction pyramid and its force polytopes P and F = P ∩ C
 * drawn at the foot, scaled so that the largest is about 0.25 m across (the
 * legend gives N per m), each facet named by its limit; the legs by their
 * links (LegModel::LinkPoints) from the base origin; the CoM with the force the contacts must
 * produce, at the same scale; the FWP's slice at the required wrench's
 * moment ({f : [f; m_req] ∈ FWP}: the net forces the contacts can push
 * while making that moment, each facet named by the limits binding on its
 * FWP facet), at the same scale around the CoM, so that the required
 * force's arrow ends inside it exactly when the CoM is feasible; and the feasible, support and
 * actuation regions on the plane of the CoM height when the analysis has
 * them.
 */
SceneView StanceScene(const Scenario& scenario, const Analysis& analysis);

}  // namespace actpoly
