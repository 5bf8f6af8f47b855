#include "actpoly/motion/trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "actpoly/wrench/lifted_lp.h"
#include "actpoly/wrench/margin.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

constexpr double kMass = 85.0;

std::vector<std::pair<std::string, Eigen::Vector3d>> Feet(int count) {
  const std::vector<Eigen::Vector3d> feet = testing::HyQFeet();
  const char* names[] = {"LF", "RF", "LH", "RH"};
  std::vector<std::pair<std::string, Eigen::Vector3d>> out;
  for (int i = 0; i < count; ++i) out.emplace_back(names[i], feet[i]);
  return out;
}

TrajectoryOptions Options() {
  TrajectoryOptions options;
  options.mass = kMass;
  return options;
}

// Nothing moves: each sample is the stance analysis' lifted LP — the first
// to the bit (the same system, built without conversions, and a cold
// start), the others within rounding (each starts from the last basis).
TEST(TrajectoryTest, AStaticMotionGivesTheStancesAnswerAtEverySample) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<TrajectorySample> samples(5);
  for (int k = 0; k < 5; ++k) {
    samples[k].t = 0.1 * k;
    samples[k].p_WCoM = Eigen::Vector3d(0.02, -0.01, 0.0);
    samples[k].feet = Feet(4);
  }
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, samples, Options());
  std::vector<FootContact> feet;
  for (const auto& [leg, p] : Feet(4)) feet.emplace_back(leg, p);
  const Stance stance(Contacts(MakeRobotContacts(hyq, feet, FrictionCone{}, true)), Eigen::Vector3d::Zero(),
                      *MakeBackend("dd"));
  LiftedLp lp(stance, 1e9);
  const LiftedContainment expected =
      lp.Contains(RequiredWrench(kMass, samples[0].p_WCoM, Eigen::Vector3d::Zero(), kDefaultGravity));
  ASSERT_EQ(verdict.samples.size(), 5u);
  EXPECT_EQ(verdict.samples[0].margin, expected.slack);
  for (const SampleVerdict& s : verdict.samples) {
    EXPECT_TRUE(s.feasible);
    EXPECT_NEAR(s.margin, expected.slack, 1e-9 * expected.slack);
    EXPECT_FALSE(s.binding.empty());
    ASSERT_EQ(s.torques.size(), 4u);
    for (const Eigen::VectorXd& qd : s.qd) EXPECT_TRUE(qd.isZero(0.0));
  }
  EXPECT_FALSE(verdict.first_infeasible);
  EXPECT_NEAR(verdict.min_margin, expected.slack, 1e-9 * expected.slack);
  EXPECT_TRUE(verdict.infeasible_intervals.empty());
}

// The exact margins: the FWP's Margin of each sample's wrench, the FWP summed
// once while the feet stay and again when one foot moves.
TEST(TrajectoryTest, ExactMarginsReuseTheFwpWhileTheStanceStays) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<TrajectorySample> samples(6);
  for (int k = 0; k < 6; ++k) {
    samples[k].t = 0.1 * k;
    samples[k].p_WCoM = Eigen::Vector3d(0.01 * k, -0.01, 0.0);
    samples[k].feet = Feet(4);
    if (k >= 4) samples[k].feet[0].second.x() += 0.02;  // LF steps forward for the last two
  }
  TrajectoryOptions options = Options();
  options.exact_margin = true;
  options.leg_dynamics = false;
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, samples, options);
  EXPECT_EQ(verdict.fwp_computations, 2);
  for (int k : {0, 5}) {
    std::vector<FootContact> feet;
    for (const auto& [leg, p] : samples[k].feet) feet.emplace_back(leg, p);
    const std::unique_ptr<ConversionBackend> dd = MakeBackend("dd");
    const Stance stance(Contacts(MakeRobotContacts(hyq, feet, FrictionCone{}, true)), Eigen::Vector3d::Zero(), *dd);
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd);
    ASSERT_TRUE(fwp.h_rep);
    const double expected =
        Margin(*fwp.h_rep, RequiredWrench(kMass, samples[k].p_WCoM, Eigen::Vector3d::Zero(), kDefaultGravity)).margin;
    ASSERT_TRUE(verdict.samples[k].exact_margin);
    EXPECT_NEAR(*verdict.samples[k].exact_margin, expected, 1e-9) << k;
  }
  EXPECT_FALSE(CheckTrajectory(hyq, samples, Options()).samples[0].exact_margin);
}

// Three feet, the CoM pushed from inside their triangle to beyond its edge:
// feasible first, then infeasible from some time on, with the limit named.
TEST(TrajectoryTest, ACrawlPushedOutOfItsSupportSaysWhenAndWhyItFails) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<TrajectorySample> samples(21);
  for (int k = 0; k <= 20; ++k) {
    samples[k].t = 0.05 * k;
    // From (0.1, 0.1) (inside LF, RF, LH) to (−0.2, −0.2) (beyond the RF–LH edge).
    samples[k].p_WCoM = Eigen::Vector3d(0.1 - 0.015 * k, 0.1 - 0.015 * k, 0.0);
    samples[k].feet = Feet(3);
  }
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, samples, Options());
  EXPECT_TRUE(verdict.samples.front().feasible);
  EXPECT_FALSE(verdict.samples.back().feasible);
  ASSERT_TRUE(verdict.first_infeasible);
  EXPECT_GT(*verdict.first_infeasible, 0.0);
  ASSERT_EQ(verdict.infeasible_intervals.size(), 1u);  // once out, it stays out
  EXPECT_EQ(verdict.infeasible_intervals[0].second, 1.0);
  EXPECT_FALSE(verdict.first_reason.empty());
  EXPECT_GE(verdict.min_margin_time, *verdict.first_infeasible);
  // Just past the support some forces within the actuation polytopes' boxes
  // still make the wrench: the first infeasible sample has a margin, by how
  // much its worst limit must give, and names that limit.
  const auto first =
      std::find_if(verdict.samples.begin(), verdict.samples.end(), [](const SampleVerdict& s) { return !s.feasible; });
  ASSERT_NE(first, verdict.samples.end());
  EXPECT_LT(first->margin, 0.0);
  EXPECT_TRUE(std::isfinite(first->margin));
  EXPECT_FALSE(first->binding.empty());
  EXPECT_EQ(verdict.first_reason, first->binding + " beyond its limit");
  for (size_t k = 1; k < verdict.samples.size(); ++k) {
    EXPECT_LE(verdict.samples[k].margin, verdict.samples[k - 1].margin + 1e-6);  // it only gets worse
  }
}

// The base bobs up and down over fixed feet: the joint speeds by finite
// differences match J⁻¹ of the foot's velocity in the base frame, and with
// the URDF legs' inertias the margins move with the motion.
TEST(TrajectoryTest, FiniteDifferenceSpeedsMatchTheBasesMotionAndDynamicsCount) {
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}});
  const double amplitude = 0.03, omega = 2.0 * std::numbers::pi * 2.0;  // 3 cm at 2 Hz
  std::vector<TrajectorySample> samples(201);
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.0025 * k;
    samples[k].t = t;
    samples[k].p_WB = Eigen::Vector3d(0, 0, amplitude * std::sin(omega * t));
    samples[k].p_WCoM = samples[k].p_WB;
    samples[k].feet = Feet(4);
  }
  const TrajectoryVerdict moving = CheckTrajectory(urdf, samples, Options());
  TrajectoryOptions still = Options();
  still.leg_dynamics = false;
  const TrajectoryVerdict quasi_static = CheckTrajectory(urdf, samples, still);
  double largest_difference = 0.0;
  for (int k = 1; k < 200; ++k) {
    const double t = samples[k].t;
    const Eigen::Vector3d v_foot_in_base(0, 0, -amplitude * omega * std::cos(omega * t));
    const LegModel& leg = urdf.leg("LF");
    LegKinematics kin = leg.MakeKinematics();
    leg.Compute(moving.samples[k].q[0], kin);
    const Eigen::Vector3d qd = kin.J_WF.leftCols<3>().fullPivLu().solve(v_foot_in_base);
    EXPECT_LT((moving.samples[k].qd[0] - qd).norm(), 1e-3 * std::max(1.0, qd.norm())) << t;
    EXPECT_TRUE(moving.samples[k].feasible);
    largest_difference =
        std::max(largest_difference, std::abs(moving.samples[k].margin - quasi_static.samples[k].margin));
  }
  EXPECT_GT(largest_difference, 0.1);  // N: the legs' own inertia shows
  // The base's twist given instead: the speeds are J⁻¹v exactly, and the
  // margins those of the finite differences within their O(h²) error.
  for (int k = 0; k <= 200; ++k) {
    samples[k].v_WB = Eigen::Vector3d(0, 0, amplitude * omega * std::cos(omega * samples[k].t));
  }
  const TrajectoryVerdict twisted = CheckTrajectory(urdf, samples, Options());
  double largest_margin_gap = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const LegModel& leg = urdf.leg("LF");
    LegKinematics kin = leg.MakeKinematics();
    leg.Compute(twisted.samples[k].q[0], kin);
    const Eigen::Vector3d qd = kin.J_WF.fullPivLu().solve(Eigen::Vector3d(-*samples[k].v_WB));
    EXPECT_LT((twisted.samples[k].qd[0] - qd).norm(), 1e-9 * std::max(1.0, qd.norm())) << k;
    if (k > 1 && k < 199) {
      EXPECT_LT((twisted.samples[k].qd[0] - moving.samples[k].qd[0]).norm(), 1e-3 * std::max(1.0, qd.norm())) << k;
      largest_margin_gap = std::max(largest_margin_gap, std::abs(twisted.samples[k].margin - moving.samples[k].margin));
    }
  }
  EXPECT_LT(largest_margin_gap, 0.05);  // N
  samples[7].v_WB.reset();
  EXPECT_THROW((void)CheckTrajectory(urdf, samples, Options()), std::invalid_argument);
}

// The same bobbing, 20 times faster (3 cm at 40 Hz): the joints pass
// hyq.urdf's 12 rad/s, and those samples are infeasible with the joint and
// its speed named, dynamics counted or not.
TEST(TrajectoryTest, AJointBeyondItsSpeedLimitMakesTheSampleInfeasible) {
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}});
  const double amplitude = 0.03, omega = 2.0 * std::numbers::pi * 40.0;
  std::vector<TrajectorySample> samples(41);
  for (int k = 0; k <= 40; ++k) {
    samples[k].t = 0.000625 * k;
    samples[k].p_WB = Eigen::Vector3d(0, 0, amplitude * std::sin(omega * samples[k].t));
    samples[k].p_WCoM = samples[k].p_WB;
    samples[k].feet = Feet(4);
  }
  for (const bool dynamics : {true, false}) {
    TrajectoryOptions options = Options();
    options.leg_dynamics = dynamics;
    const TrajectoryVerdict verdict = CheckTrajectory(urdf, samples, options);
    int too_fast = 0;
    for (const SampleVerdict& s : verdict.samples) {
      if (s.reason.find("beyond its speed limit of 12 rad/s") == std::string::npos) continue;
      ++too_fast;
      EXPECT_FALSE(s.feasible);
      EXPECT_EQ(s.margin, -std::numeric_limits<double>::infinity());
      EXPECT_NE(s.reason.find("_joint) turns at "), std::string::npos) << s.reason;
    }
    EXPECT_GT(too_fast, 5);   // near the middle of each stroke
    EXPECT_LT(too_fast, 41);  // not at its ends
    EXPECT_TRUE(verdict.first_infeasible);
  }
}

// Joint angles given per sample (a whole-body planner's) instead of IK: the
// same verdicts as IK's angles; angles that do not put the foot where the
// sample says, or lie outside the limits, are refused naming the sample.
TEST(TrajectoryTest, GivenJointAnglesReplaceTheInverseKinematics) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<TrajectorySample> samples(11);
  for (int k = 0; k <= 10; ++k) {
    samples[k].t = 0.05 * k;
    samples[k].p_WB = Eigen::Vector3d(0.01 * k, 0.0, 0.0);
    samples[k].p_WCoM = samples[k].p_WB + Eigen::Vector3d(0.02, 0.01, 0.0);
    samples[k].feet = Feet(4);
  }
  const TrajectoryVerdict by_ik = CheckTrajectory(hyq, samples, Options());
  std::vector<TrajectorySample> given = samples;
  for (int k = 0; k <= 10; ++k) {
    for (std::size_t i = 0; i < 4; ++i) given[k].joint_positions.push_back(by_ik.samples[k].q[i]);
  }
  const TrajectoryVerdict by_planner = CheckTrajectory(hyq, given, Options());
  for (int k = 0; k <= 10; ++k) {
    EXPECT_EQ(by_planner.samples[k].q, by_ik.samples[k].q);
    EXPECT_EQ(by_planner.samples[k].margin, by_ik.samples[k].margin) << k;
    EXPECT_EQ(by_planner.samples[k].binding, by_ik.samples[k].binding);
  }
  const auto message = [&](const std::vector<TrajectorySample>& motion) {
    try {
      (void)CheckTrajectory(hyq, motion, Options());
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::vector<TrajectorySample> moved = given;
  (*moved[3].joint_positions[1])[2] += 0.1;  // RF's knee: its foot is elsewhere
  EXPECT_NE(message(moved).find("samples[3] (t = 0.15 s): feet.RF is "), std::string::npos) << message(moved);
  moved = given;
  (*moved[2].joint_positions[0])[1] = 3.0;  // beyond LF's hip limit
  EXPECT_NE(message(moved).find("samples[2] (t = 0.1 s): joint_positions.LF ("), std::string::npos) << message(moved);
  moved = given;
  moved[4].joint_positions.pop_back();
  EXPECT_NE(message(moved).find("samples[4] (t = 0.2 s): joint_positions must be empty or one per foot (4), got 3"),
            std::string::npos)
      << message(moved);
}

TEST(TrajectoryTest, BadMotionsAreRefusedNamingTheSample) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const auto message = [&](const std::vector<TrajectorySample>& samples, TrajectoryOptions options) {
    try {
      (void)CheckTrajectory(hyq, samples, options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({}, Options()).find("at least one sample"), std::string::npos);
  std::vector<TrajectorySample> two(2);
  two[0].feet = two[1].feet = Feet(4);
  EXPECT_NE(message(two, Options()).find("samples[1] (t = 0 s): t must be finite and later"), std::string::npos);
  two[1].t = 0.1;
  two[1].feet.emplace_back("XX", Eigen::Vector3d::Zero());
  EXPECT_NE(message(two, Options()).find("samples[1] (t = 0.1 s): robot 'hyq' has no leg 'XX'"), std::string::npos)
      << message(two, Options());
  two[1].feet.pop_back();
  TrajectoryOptions weightless = Options();
  weightless.mass = 0.0;
  EXPECT_NE(message(two, weightless).find("mass"), std::string::npos);
  // A foot out of reach, and a flight phase: infeasible samples, with why.
  two[0].feet[0].second.z() = -2.0;
  two[1].feet.clear();
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, two, Options());
  EXPECT_FALSE(verdict.samples[0].feasible);
  EXPECT_FALSE(verdict.samples[0].reason.empty());
  EXPECT_EQ(verdict.samples[1].reason, "no foot is in contact (a flight phase)");
  EXPECT_EQ(verdict.first_infeasible, 0.0);
}

}  // namespace
}  // namespace actpoly
