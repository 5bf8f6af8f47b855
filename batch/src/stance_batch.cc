#include "actpoly/batch/stance_batch.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "actpoly/backends/backend.h"
#include "actpoly/geometry/internal/validation.h"
#include "parallel_chunks.h"

namespace actpoly {
namespace {

void CheckStanceCase(const Robot& robot, const StanceCase& s, std::size_t k) {
  try {
    internal::CheckFinite("p_WCoM", s.p_WCoM);
    internal::CheckFinite("p_WB", s.p_WB);
    internal::CheckFinite("R_WB", s.R_WB.coeffs());
    if (!(s.R_WB.norm() > 0.5)) throw std::invalid_argument("R_WB must be a unit quaternion");
    if (!std::isfinite(s.mu) || s.mu <= 0.0) {
      throw std::invalid_argument("mu = " + std::to_string(s.mu) + " must be finite and positive");
    }
    if (!std::isfinite(s.torque_scale) || s.torque_scale <= 0.0) {
      throw std::invalid_argument("torque_scale = " + std::to_string(s.torque_scale) + " must be finite and positive");
    }
    for (const auto& [leg, p] : s.feet) {
      (void)robot.leg(leg);  // throws, listing the legs
      internal::CheckFinite("feet." + leg, p);
    }
  } catch (const std::invalid_argument& e) {
    std::ostringstream where;
    where << "stances[" << k << "]: " << e.what();
    throw std::invalid_argument(where.str());
  }
}

// One stance's verdict: the feet and friction in the base frame, the torque
// limits scaled, the static wrench of the CoM about the base origin.
SampleVerdict LabelStance(const Robot& robot, const StanceCase& s, const StanceCheckOptions& options,
                          const ConversionBackend& dd) {
  const Eigen::Matrix3d R = s.R_WB.normalized().toRotationMatrix();
  const Eigen::Matrix3d Rt = R.transpose();
  FrictionCone cone = options.friction;
  cone.mu = s.mu;
  cone.normal = Rt * options.friction.normal;
  std::vector<FootContact> feet;
  for (const auto& [leg, p_WF] : s.feet) {
    FootContact& foot = feet.emplace_back(leg, Rt * (p_WF - s.p_WB), cone);
    if (s.torque_scale != 1.0) {
      foot.tau_min = s.torque_scale * robot.leg(leg).tau_min();
      foot.tau_max = s.torque_scale * robot.leg(leg).tau_max();
    }
  }
  const Wrench w =
      RequiredWrench(options.mass, Rt * (s.p_WCoM - s.p_WB), Eigen::Vector3d::Zero(), Rt * options.gravity);
  StanceCheckOptions with_forces = options;
  with_forces.max_normal_force = true;  // a column of every dataset
  return CheckStance(robot, feet, w, cone, R, with_forces, dd);
}

}  // namespace

std::vector<SampleVerdict> LabelStances(const Robot& robot, const std::vector<StanceCase>& stances,
                                        const StanceCheckOptions& options, const BatchOptions& batch) {
  if (!std::isfinite(options.mass) || options.mass <= 0.0) {
    throw std::invalid_argument("mass = " + std::to_string(options.mass) + " kg must be finite and positive");
  }
  options.friction.Validate();
  for (std::size_t k = 0; k < stances.size(); ++k) CheckStanceCase(robot, stances[k], k);
  std::vector<SampleVerdict> verdicts(stances.size());
  internal::ParallelChunks(stances.size(), batch, [&](std::size_t begin, std::size_t end) {
    const std::unique_ptr<ConversionBackend> dd = MakeBackend("dd");  // the chunk's own
    for (std::size_t k = begin; k < end; ++k) verdicts[k] = LabelStance(robot, stances[k], options, *dd);
  });
  return verdicts;
}

std::vector<TrajectoryVerdict> CheckTrajectories(const Robot& robot,
                                                 const std::vector<std::vector<TrajectorySample>>& motions,
                                                 const TrajectoryOptions& options, const BatchOptions& batch) {
  std::vector<TrajectoryVerdict> verdicts(motions.size());
  BatchOptions per_motion = batch;
  per_motion.chunk = 1;  // a motion is already many samples
  internal::ParallelChunks(motions.size(), per_motion, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) verdicts[k] = CheckTrajectory(robot, motions[k], options);
  });
  return verdicts;
}

}  // namespace actpoly
