#pragma once

#include <random>

#include "actpoly/legs/leg_model.h"

/** Checks shared by the leg-model tests. */
namespace actpoly::testing {

/** A configuration drawn uniformly within the leg's joint limits (within ±π
 * for a joint without limits). */
inline Eigen::VectorXd RandomConfiguration(const LegModel& leg, std::mt19937& rng) {
  Eigen::VectorXd q(leg.num_joints());
  for (int j = 0; j < leg.num_joints(); ++j) {
    const double lo = std::isfinite(leg.q_min()[j]) ? leg.q_min()[j] : -M_PI;
    const double hi = std::isfinite(leg.q_max()[j]) ? leg.q_max()[j] : M_PI;
    q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

/** The largest difference between J_WF(q) and central differences of p_WF
 * (step 1e-6), over the columns: ≈ 1e-10 for a correct Jacobian. */
inline double JacobianDifferenceError(const LegModel& leg, const Eigen::VectorXd& q) {
  constexpr double h = 1e-6;
  LegKinematics k = leg.MakeKinematics(), plus = leg.MakeKinematics(), minus = leg.MakeKinematics();
  leg.Compute(q, k);
  double error = 0.0;
  for (int j = 0; j < leg.num_joints(); ++j) {
    Eigen::VectorXd q_plus = q, q_minus = q;
    q_plus[j] += h;
    q_minus[j] -= h;
    leg.Compute(q_plus, plus);
    leg.Compute(q_minus, minus);
    error = std::max(error, ((plus.p_WF - minus.p_WF) / (2 * h) - k.J_WF.col(j)).norm());
  }
  return error;
}

}  // namespace actpoly::testing
