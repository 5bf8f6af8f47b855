#include "actpoly/motion/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "actpoly/wrench/lifted_lp.h"
#include "actpoly/wrench/margin.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "actpoly/wrench/robot_stance.h"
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

// Nothing moves: each sample is the stance analysis' lifted LP, to the bit.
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
  for (const SampleVerdict& s : verdict.samples) {
    EXPECT_TRUE(s.feasible);
    EXPECT_EQ(s.margin, expected.slack);
    EXPECT_FALSE(s.binding.empty());
    ASSERT_EQ(s.torques.size(), 4u);
    for (const Eigen::VectorXd& qd : s.qd) EXPECT_TRUE(qd.isZero(0.0));
  }
  EXPECT_FALSE(verdict.first_infeasible);
  EXPECT_EQ(verdict.min_margin, expected.slack);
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
  EXPECT_EQ(verdict.min_margin_time, *verdict.first_infeasible);
  // Past the support the lifted LP has no forces at all; the reason names
  // the limit that bound the last feasible sample.
  EXPECT_NE(verdict.first_reason.find("the last feasible sample"), std::string::npos) << verdict.first_reason;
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
    largest_difference = std::max(largest_difference, std::abs(moving.samples[k].margin - quasi_static.samples[k].margin));
  }
  EXPECT_GT(largest_difference, 0.1);  // N: the legs' own inertia shows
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
