#pragma once

#include <cstdint>
#include <memory>
#include <random>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/callback_leg.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/wrench/stance.h"

namespace actpoly::testing {

/** HyQ on its first `legs` feet of LF, RF, LH, RH near (±0.3, ±0.2, −0.5) m,
 * torque limits 50/100/100 N·m, μ = 0.8, k = 4 (inner), moments about the
 * base origin. */
Stance HyQStance(int legs, const ConversionBackend& backend, const FrictionCone& friction = FrictionCone{});

/** HyQ on the demo's rectangular stance, feet at (±0.35, ±0.25, −0.55) m
 * with leg masses: mirror-symmetric, so many facets of its FWP have
 * dependent summand faces (parallel edges and faces of mirrored legs). */
Stance HyQSymmetricStance(const ConversionBackend& backend);

/**
 * How a near-symmetric stance departs from HyQSymmetricStance: what a real
 * robot's state looks like. Each field moves every leg by its own seeded
 * random amount of the given size; zero keeps the symmetric value.
 */
struct NearSymmetry {
  double foot_shift = 0.0;      ///< m, each foot coordinate moved by up to this
  double joint_shift = 0.0;     ///< rad, each IK joint angle moved by up to this (the foot then follows)
  int joint_decimals = -1;      ///< ≥ 0: LF's IK joint angles rounded to this many decimals, as an encoder reads
  double normal_tilt = 0.0;     ///< rad, each cone normal tilted by up to this
  double uniform_torque = 0.0;  ///< N·m, > 0: every joint's limit this one value (else 50/100/100)
  double torque_spread = 0.0;   ///< relative, each joint's torque limit scaled by 1 ± up to this
  double mu_spread = 0.0;       ///< relative, each leg's μ scaled by 1 ± up to this (a per-leg override)
  /** > 0: LF, RF and LH on the body's x axis, RF this far off it (m), RH
   * at its corner; 0: the rectangle. */
  double collinear_gap = 0.0;
  /** > 0: LF and RF both under the body's midline, this far apart (m);
   * 0: the rectangle. */
  double coincident_gap = 0.0;
};

/** HyQSymmetricStance departed from by `near` (seeded by `seed`). */
Stance NearSymmetricHyQStance(const NearSymmetry& near, std::uint64_t seed, const ConversionBackend& backend);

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
