// Random HyQ motions (the base wandering and rolling over three or four
// fixed feet, the CoM swinging): every 10th sample's verdict agrees with
// the exact FWP H-rep of that sample's stance, and the margins are
// continuous in t.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/motion/trajectory.h"
#include "actpoly/wrench/margin.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

RC_GTEST_PROP(TrajectoryPropertyTest, EveryTenthSampleAgreesWithTheExactFwp, ()) {
  static const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  static const auto dd = MakeBackend("dd");
  const int feet_down = *rc::gen::inRange(3, 5);
  const double roll = *rc::gen::inRange(-10, 11) * 0.01, swing = *rc::gen::inRange(0, 21) * 0.01;
  const double frequency = *rc::gen::inRange(1, 4) * 0.5;
  const std::vector<Eigen::Vector3d> feet = testing::HyQFeet();
  const char* names[] = {"LF", "RF", "LH", "RH"};
  std::vector<TrajectorySample> samples(41);
  for (int k = 0; k <= 40; ++k) {
    TrajectorySample& s = samples[k];
    s.t = 0.01 * k;
    const double phase = 2.0 * std::numbers::pi * frequency * s.t;
    s.p_WB = Eigen::Vector3d(0.02 * std::sin(phase), 0.0, 0.01 * std::cos(phase));
    s.R_WB = Eigen::AngleAxisd(roll * std::sin(phase), Eigen::Vector3d::UnitX());
    s.p_WCoM = s.p_WB + Eigen::Vector3d(swing * std::sin(phase), 0.5 * swing * std::cos(phase), 0.0);
    for (int i = 0; i < feet_down; ++i) s.feet.emplace_back(names[i], feet[i]);
  }
  TrajectoryOptions options;
  options.mass = 85.0;
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, samples, options);
  for (int k = 0; k <= 40; k += 10) {
    const TrajectorySample& s = samples[k];
    const SampleVerdict& v = verdict.samples[k];
    RC_ASSERT(v.reason.empty() || !v.feasible);
    if (v.q.empty()) continue;  // a foot out of reach: no stance to compare
    // The same stance, from the joint angles the check used, and its FWP.
    const Eigen::Matrix3d Rt = s.R_WB.toRotationMatrix().transpose();
    FrictionCone cone = options.friction;
    cone.normal = Rt * options.friction.normal;
    std::vector<FootContact> stance_feet;
    for (std::size_t i = 0; i < v.contacts.size(); ++i) {
      stance_feet.push_back(FootContact::AtJointAngles(v.contacts[i], v.q[i], cone));
    }
    const Stance stance(Contacts(MakeRobotContacts(hyq, stance_feet, cone, kDefaultGravity)), Eigen::Vector3d::Zero(), *dd);
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd);
    if (!fwp.succeeded()) {
      RC_TAG("FWP not computed");
      continue;
    }
    // The check's CoM acceleration is by finite differences (central inside,
    // at the ends the second difference of the three nearest samples): the
    // wrench it used, rebuilt from the CoM path.
    const double h = 0.01;
    const int middle = std::clamp(k, 1, 39);
    const Eigen::Vector3d a(
        (samples[middle + 1].p_WCoM - 2.0 * samples[middle].p_WCoM + samples[middle - 1].p_WCoM) / (h * h));
    const Wrench used =
        RequiredWrench(options.mass, Rt * (s.p_WCoM - s.p_WB), Eigen::Vector3d::Zero(), Rt * options.gravity, Rt * a);
    const double margin = Margin(*fwp.h_rep, used).margin;
    if (std::abs(margin) < 1e-3) continue;  // on the boundary either answer is right
    RC_ASSERT((margin > 0.0) == v.feasible);
  }
}

// Margins are continuous in t: the same smooth random motion sampled four
// times more densely has its largest step between samples shrink with the
// sampling (Lipschitz: about four times; at least twice asked), which a
// margin that jumped — a limit turning redundant, a branch switch — would not.
RC_GTEST_PROP(TrajectoryPropertyTest, MarginsAreContinuousInTime, ()) {
  static const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const int feet_down = *rc::gen::inRange(3, 5);
  const double roll = *rc::gen::inRange(-10, 11) * 0.01, swing = *rc::gen::inRange(0, 11) * 0.01;
  const std::vector<Eigen::Vector3d> feet = testing::HyQFeet();
  const char* names[] = {"LF", "RF", "LH", "RH"};
  const auto largest_step = [&](int per_interval) {
    const int n = 40 * per_interval;
    std::vector<TrajectorySample> samples(static_cast<std::size_t>(n + 1));
    for (int k = 0; k <= n; ++k) {
      TrajectorySample& s = samples[static_cast<std::size_t>(k)];
      s.t = 0.4 * k / n;
      const double phase = 2.0 * std::numbers::pi * s.t;
      s.p_WB = Eigen::Vector3d(0.02 * std::sin(phase), 0.0, 0.01 * std::cos(phase));
      s.R_WB = Eigen::AngleAxisd(roll * std::sin(phase), Eigen::Vector3d::UnitX());
      s.p_WCoM = s.p_WB + Eigen::Vector3d(swing * std::sin(phase), 0.5 * swing * std::cos(phase), 0.0);
      s.a_WCoM = Eigen::Vector3d::Zero();  // quasi-static: only the stance moves
      for (int i = 0; i < feet_down; ++i) s.feet.emplace_back(names[i], feet[i]);
    }
    TrajectoryOptions options;
    options.mass = 85.0;
    const TrajectoryVerdict verdict = CheckTrajectory(hyq, samples, options);
    double step = 0.0;
    for (std::size_t k = 1; k < verdict.samples.size(); ++k) {
      const double a = verdict.samples[k - 1].margin, b = verdict.samples[k].margin;
      if (std::isfinite(a) && std::isfinite(b)) step = std::max(step, std::abs(b - a));
    }
    return step;
  };
  const double coarse = largest_step(1), dense = largest_step(4);
  RC_TAG(coarse > 1e-3 ? "moving margin" : "still margin");
  RC_ASSERT(dense <= 0.5 * coarse + 1e-6);
}

}  // namespace
}  // namespace actpoly
