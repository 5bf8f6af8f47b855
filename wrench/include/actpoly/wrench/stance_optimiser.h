#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/robot.h"
#include "actpoly/wrench/feasibility.h"
#include "actpoly/wrench/robot_stance.h"

namespace actpoly {

/** What the stance optimiser may move and how hard it searches. */
struct StanceOptimiserOptions {
  bool optimise_height = false;  ///< also move the CoM along z
  double search_radius = 0.25;   ///< m: |x − x₀|, |y − y₀| ≤ this
  double height_radius = 0.1;    ///< m: |z − z₀| ≤ this, when optimise_height
  double initial_step = 0.05;    ///< m: the first simplex's size
  double tolerance = 1e-4;       ///< m: stop when the CoM moves less than this
  int max_evaluations = 300;     ///< each one IK, Jacobians, the FWP and a margin
  double characteristic_length = kDefaultCharacteristicLength;  ///< L of the margin (m)
};

/** A robot standing on feet fixed in the world, its body free to translate:
 * the base, the CoM and the reference point O move together. */
struct StandingRobot {
  Robot robot;  ///< (cheap to copy: it shares its legs)
  std::vector<FootContact> feet;  ///< in the starting base frame (the world frame W)
  FrictionCone friction;          ///< for the feet that do not set their own
  bool include_leg_gravity = true;
  double mass = 0.0;                                    ///< kg
  Eigen::Vector3d p_WCoM = Eigen::Vector3d::Zero();    ///< the CoM at the start (m)
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();      ///< O, fixed to the body (m, base frame)
  Eigen::Vector3d gravity = kDefaultGravity;
};

/** The stance optimiser's answer. */
struct StanceOptimum {
  Eigen::Vector3d p_WCoM = Eigen::Vector3d::Zero();  ///< the best CoM found (W: the starting base frame, m)
  double margin = 0.0;          ///< its static margin (N, scaled metric), by a fresh computation
  double initial_margin = 0.0;  ///< the starting CoM's
  double margin_gain() const { return margin - initial_margin; }
  std::vector<Eigen::VectorXd> q;  ///< the joint angles there, per foot (IK)
  int evaluations = 0;             ///< objective evaluations
  int rejected = 0;                ///< of them, with margin −∞ (a foot out of reach, or an empty FWP)
  std::string nlopt_status;        ///< NLopt's result, e.g. "XTOL_REACHED"
  bool converged = false;          ///< NLopt reported success (not a failure or forced stop)
};

/**
 * The static margin with the body shifted by δ: each foot at p_WF − δ in
 * the base frame, so inverse kinematics (within the joint limits), the
 * Jacobians, the actuation polytopes and the FWP (SumMethod::
 * kStructuredStrict) are recomputed; then Margin(FWP, RequiredWrench(mass,
 * p_WCoM, p_WO, gravity), L) about the body-fixed O. Where the walk meets a
 * tie it cannot settle (exactly symmetric stances) the body is moved by up
 * to 0.2 µm more to break it. −∞ when some foot is out of reach, the FWP is
 * empty, or the tie persists. `q`, if not null, gets the joint angles.
 * @throws std::invalid_argument for an unknown or repeated leg, m ≤ 0 or a
 *   non-finite argument.
 */
double StaticMargin(const StandingRobot& standing, const Eigen::Vector3d& shift, const ConversionBackend& backend,
                    double characteristic_length = kDefaultCharacteristicLength,
                    std::vector<Eigen::VectorXd>* q = nullptr);

/**
 * The CoM position p_WCoM + δ that maximises StaticMargin(standing, δ) over
 * the box the options set about the start, by NLopt's COBYLA (LN_COBYLA):
 * derivative-free, because the margin is a minimum over facets and not
 * smooth, and its linear models suit such a function (on the HyQ tests it
 * needs a fifth of Subplex's evaluations, each an FWP), then a compass
 * search with steps of 4, 2 and 1 tolerances, because COBYLA can stop just
 * past a kink or a plateau's edge where the margin still falls steeply. The
 * margin can be flat along directions no facet depends on; the optimum is
 * then one point of that plateau. The optimum's margin is recomputed before
 * it is returned.
 * @throws std::invalid_argument for bad options or a standing robot whose
 *   start StaticMargin rejects or whose feet are out of reach at the start.
 */
StanceOptimum OptimiseStance(const StandingRobot& standing, const ConversionBackend& backend,
                             const StanceOptimiserOptions& options = {});

}  // namespace actpoly
