#pragma once

#include <cstdint>
#include <random>

#include <memory>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/callback_leg.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/wrench/stance.h"

namespace actpoly::testing {

/** HyQ on its first `legs` feet of LF, RF, LH, RH near (±0.3, ±0.2, −0.5) m,
 * torque limits 50/100/100 N·m, μ = 0.8, k = 4 (inner), moments about the
 * base origin: the fixture of issue 5. */
Stance HyQStance(int legs, const ConversionBackend& backend, const FrictionCone& friction = FrictionCone{});

/** HyQ on the demo's rectangular stance, feet at (±0.35, ±0.25, −0.55) m
 * with leg masses: mirror-symmetric, so many facets of its FWP have
 * dependent summand faces (parallel edges and faces of mirrored legs). */
Stance HyQSymmetricStance(const ConversionBackend& backend);

/** A random contact `index` of a quadruped (the sign pattern of its foot
 * follows the index): a foot near (±0.3, ±0.2, −0.5) m, a random 3×3 Jacobian
 * with entries of order 0.3 m, torque limits of 30–150 N·m, a leg weight
 * within them, a cone normal tilted up to 0.2 rad, μ ∈ [0.3, 1.2], 3–6
 * faces, inner or outer. */
Contact RandomContact(int index, std::mt19937_64& rng);

/** A random quadruped on `legs` of RandomContact's feet, from `seed`. */
Stance RandomQuadrupedStance(int legs, std::uint64_t seed, const ConversionBackend& backend);

/** A random quadruped symmetric under the mirror y → −y: random left legs
 * (RandomContact 0 and 1, cone normals in the xz-plane), each followed by
 * its mirror image on the right; the first `legs` of LF, RF, LH, RH.
 * Mirrored legs give sum faces with shared directions (degenerate facets). */
Stance MirroredQuadrupedStance(int legs, std::uint64_t seed, const ConversionBackend& backend);

/** HyQ's leg `name` plugged in through user callbacks (its analytic p and
 * J), as a Python user would: the CallbackLeg route on a known leg. */
std::shared_ptr<CallbackLeg> HyQThroughCallbacks(HyQLegName name);

/** Every sum Σ_i G_i v_i of one vertex v_i of each contact's set (P or F,
 * by `set`): the generic route's input and the checks' generators. */
VPolytope VertexSums(const Stance& stance, Conversion ContactSets::*set);

/** The feet of HyQStance. */
std::vector<Eigen::Vector3d> HyQFeet();

}  // namespace actpoly::testing
