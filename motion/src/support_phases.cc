#include "actpoly/motion/support_phases.h"

#include <stdexcept>

#include "actpoly/backends/backend.h"
#include "actpoly/wrench/robot_stance.h"

namespace actpoly {
namespace {

// The static feasible region of sample k's stance, in the world (x, y).
Region PhaseRegion(const Robot& robot, const TrajectorySample& s, const SampleVerdict& v,
                   const TrajectoryOptions& options, const ConversionBackend& dd) {
  if (v.q.size() != s.feet.size()) {
    Region failed;
    failed.message = "its middle sample was not set up: " + v.reason;
    return failed;
  }
  const Eigen::Matrix3d R = s.R_WB.normalized().toRotationMatrix();
  FrictionCone cone = options.friction;
  cone.normal = R.transpose() * options.friction.normal;
  std::vector<FootContact> feet;
  for (std::size_t i = 0; i < s.feet.size(); ++i) feet.push_back(FootContact::AtJointAngles(s.feet[i].first, v.q[i]));
  const Stance stance(Contacts(MakeRobotContacts(
                          robot, feet, cone, LegGravity(options.include_leg_gravity, R.transpose() * options.gravity))),
                      Eigen::Vector3d::Zero(), dd);
  const Eigen::Vector3d com_B = R.transpose() * (s.p_WCoM - s.p_WB);
  RegionQuery query;
  query.mass = options.mass;
  query.height = com_B.z();
  query.gravity = R.transpose() * options.gravity;
  Region region = RegionByPreimage(stance, ContactLimits::kFrictionAndActuation, query, dd);
  for (Eigen::Index c = 0; c < region.vertices.cols(); ++c) {
    const Eigen::Vector3d p_W = R * Eigen::Vector3d(region.vertices(0, c), region.vertices(1, c), com_B.z()) + s.p_WB;
    region.vertices.col(c) = p_W.head<2>();
  }
  return region;
}

}  // namespace

std::vector<SupportPhase> SupportPhases(const Robot& robot, const std::vector<TrajectorySample>& samples,
                                        const TrajectoryVerdict& verdict, const TrajectoryOptions& options) {
  if (verdict.samples.size() != samples.size()) {
    throw std::invalid_argument("the verdict has " + std::to_string(verdict.samples.size()) + " samples, the motion " +
                                std::to_string(samples.size()));
  }
  const auto dd = MakeBackend("dd");
  std::vector<SupportPhase> phases;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (samples[k].feet.empty()) continue;  // a flight phase has no region
    if (!phases.empty() && phases.back().last + 1 == k && samples[k].feet == samples[k - 1].feet) {
      phases.back().last = k;
      continue;
    }
    SupportPhase& phase = phases.emplace_back();
    phase.first = phase.last = k;
    phase.feet.resize(2, static_cast<Eigen::Index>(samples[k].feet.size()));
    for (std::size_t i = 0; i < samples[k].feet.size(); ++i) {
      phase.legs.push_back(samples[k].feet[i].first);
      phase.feet.col(static_cast<Eigen::Index>(i)) = samples[k].feet[i].second.head<2>();
    }
  }
  for (SupportPhase& phase : phases) {
    const std::size_t middle = (phase.first + phase.last) / 2;
    phase.feasible = PhaseRegion(robot, samples[middle], verdict.samples[middle], options, *dd);
  }
  return phases;
}

}  // namespace actpoly
