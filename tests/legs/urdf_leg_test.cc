#include "actpoly/legs/urdf_leg.h"

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "actpoly/legs/hyq.h"
#include "leg_checks.h"

namespace actpoly {
namespace {

using testing::RandomConfiguration;

std::string RobotFile(const std::string& name) { return std::string(ACTPOLY_ROBOTS_DIR) + "/" + name + ".urdf"; }

struct ShippedRobot {
  std::string file, base;
  std::vector<std::pair<std::string, std::string>> feet;
  int joints_per_leg;
};

const std::vector<ShippedRobot>& ShippedRobots() {
  static const std::vector<ShippedRobot> robots = {
      {"hyq", "trunk", {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}}, 3},
      {"hyq_ankle", "trunk", {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}}, 4},
      {"solo12_like", "base_link", {{"FL", "FL_FOOT"}, {"FR", "FR_FOOT"}, {"HL", "HL_FOOT"}, {"HR", "HR_FOOT"}}, 3},
  };
  return robots;
}

Robot LoadShipped(const ShippedRobot& robot) {
  return MakeUrdfRobot(UrdfDescription::FromFile(RobotFile(robot.file)), robot.base, robot.feet);
}

TEST(UrdfLegTest, HyQUrdfMatchesTheAnalyticModel) {
  const Robot urdf = LoadShipped(ShippedRobots()[0]);
  std::mt19937 rng(11);
  for (const HyQLegName name : {HyQLegName::kLF, HyQLegName::kRF, HyQLegName::kLH, HyQLegName::kRH}) {
    const HyQLeg analytic(name, HyQDefaultTorqueLimits());
    const LegModel& leg = urdf.leg(ToString(name));
    EXPECT_EQ(leg.q_min(), analytic.q_min());
    EXPECT_EQ(leg.q_max(), analytic.q_max());
    EXPECT_EQ(leg.tau_max(), analytic.tau_max());
    EXPECT_EQ(leg.tau_min(), analytic.tau_min());
    LegKinematics a = analytic.MakeKinematics(), u = leg.MakeKinematics();
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::VectorXd q = RandomConfiguration(analytic, rng);
      analytic.Compute(q, a);
      leg.Compute(q, u);
      ASSERT_LT((a.p_WF - u.p_WF).cwiseAbs().maxCoeff(), 1e-12) << ToString(name) << " q = " << q.transpose();
      ASSERT_LT((a.J_WF - u.J_WF).cwiseAbs().maxCoeff(), 1e-12) << ToString(name) << " q = " << q.transpose();
    }
  }
  EXPECT_NEAR(urdf.mass(), 85.0, 1e-9);
}

// The links drawn: the URDF's segment frames are the analytic model's joint
// axis points (HAA, HFE, KFE), then the foot; the analytic links have the
// model's lengths.
TEST(UrdfLegTest, HyQUrdfLinksAreTheAnalyticModelsJoints) {
  const Robot urdf = LoadShipped(ShippedRobots()[0]);
  std::mt19937 rng(13);
  for (const HyQLegName name : {HyQLegName::kLF, HyQLegName::kRH}) {
    const HyQLeg analytic(name, HyQDefaultTorqueLimits());
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = RandomConfiguration(analytic, rng);
      const Eigen::Matrix3Xd a = analytic.LinkPoints(q), u = urdf.leg(ToString(name)).LinkPoints(q);
      ASSERT_EQ(a.cols(), 4);
      ASSERT_EQ(u.cols(), 4);
      EXPECT_LT((a - u).cwiseAbs().maxCoeff(), 1e-12) << ToString(name);
      EXPECT_EQ(a.col(0), analytic.p_WHaa());
      EXPECT_NEAR((a.col(1) - a.col(0)).norm(), HyQGeometry::kHaaToHfe, 1e-12);
      EXPECT_NEAR((a.col(2) - a.col(1)).norm(), HyQGeometry::kUpperLeg, 1e-12);
      EXPECT_NEAR((a.col(3) - a.col(2)).norm(), HyQGeometry::kLowerLeg, 1e-12);
    }
  }
  EXPECT_THROW((void)urdf.leg("LF").LinkPoints(Eigen::Vector2d::Zero()), std::invalid_argument);
}

TEST(UrdfLegTest, ShippedLegsHaveConsistentJacobiansAndInverseKinematics) {
  for (const ShippedRobot& shipped : ShippedRobots()) {
    const Robot robot = LoadShipped(shipped);
    ASSERT_EQ(robot.num_legs(), 4);
    EXPECT_GT(robot.mass(), 0.0);
    std::mt19937 rng(12);
    for (const auto& leg : robot.legs()) {
      ASSERT_EQ(leg->num_joints(), shipped.joints_per_leg) << shipped.file;
      LegKinematics k = leg->MakeKinematics();
      for (int trial = 0; trial < 40; ++trial) {
        const Eigen::VectorXd q = RandomConfiguration(*leg, rng);
        EXPECT_LT(testing::JacobianDifferenceError(*leg, q), 1e-8) << shipped.file << " " << leg->name();
        leg->Compute(q, k);
        const Eigen::Vector3d target = k.p_WF;
        const IkResult ik = leg->InverseKinematics(target);
        ASSERT_TRUE(ik.ok()) << shipped.file << " " << leg->name() << ": " << ik.message;
        EXPECT_TRUE(leg->WithinJointLimits(ik.q)) << ik.q.transpose();
        leg->Compute(ik.q, k);
        EXPECT_LT((k.p_WF - target).norm(), 1e-10) << shipped.file << " " << leg->name();
        EXPECT_NEAR(ik.residual, (k.p_WF - target).norm(), 1e-15);
      }
    }
  }
}

// A planar two-link leg hanging from `base` (links l1 = 0.4, l2 = 0.3 m, both
// joints about y), with the masses' centres on the links, a motor fixed to
// the thigh on a side branch, and a tilted, offset fixed frame before the
// hip: small enough to compute g(q) by hand.
constexpr double kL1 = 0.4, kC1 = 0.15, kC2 = 0.12, kM1 = 2.0, kM2 = 1.0, kMotor = 0.5, kMotorAt = 0.1;

std::string TwoLinkUrdf(const std::string& hip_type = "revolute",
                        const std::string& knee_limit = R"(<limit lower="-2" upper="2" effort="30" velocity="1"/>)") {
  return R"(<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"/>
  <link name="mount"><inertial><origin xyz="0 0 0"/><mass value="7"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="mount_joint" type="fixed"><parent link="base"/><child link="mount"/><origin xyz="0.1 0.2 0" rpy="0 0 0"/></joint>
  <link name="thigh"><inertial><origin xyz="0 0 -0.15"/><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hip" type=")" +
         hip_type +
         R"("><parent link="mount"/><child link="thigh"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="40" velocity="1"/></joint>
  <link name="motor"><inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="motor_joint" type="fixed"><parent link="thigh"/><child link="motor"/><origin xyz="0 0.05 -0.1"/></joint>
  <link name="shank"><inertial><origin xyz="0 0 -0.12"/><mass value="1"/><inertia ixx="0.05" iyy="0.05" izz="0.005" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="knee" type="revolute"><parent link="thigh"/><child link="shank"/><origin xyz="0 0 -0.4"/><axis xyz="0 1 0"/>)" +
         knee_limit + R"(</joint>
  <link name="foot"/>
  <joint name="foot_joint" type="fixed"><parent link="shank"/><child link="foot"/><origin xyz="0 0 -0.3"/></joint>
  <link name="other_leg"/>
  <joint name="other_joint" type="revolute"><parent link="base"/><child link="other_leg"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="5" velocity="1"/></joint>
</robot>)";
}

TEST(UrdfLegTest, KdlGravityTorquesMatchAHandComputation) {
  const UrdfLeg leg(UrdfDescription::FromString(TwoLinkUrdf()), "two_link", "base", "foot");
  ASSERT_EQ(leg.num_joints(), 2);
  EXPECT_EQ(leg.joint_names(), (std::vector<std::string>{"hip", "knee"}));
  EXPECT_DOUBLE_EQ(leg.mass(), kM1 + kM2 + kMotor);
  EXPECT_EQ(leg.tau_max(), Eigen::Vector2d(40, 30));
  LegKinematics k = leg.MakeKinematics();
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> component(-12.0, 12.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(leg, rng);
    // Standard gravity, then a gravity vector of any direction (a tilted
    // base sees the world's gravity turned): g is its own everywhere.
    const Eigen::Vector3d standard(0.0, 0.0, -9.81);
    const Eigen::Vector3d turned(component(rng), component(rng), component(rng));
    for (const Eigen::Vector3d& gravity : {standard, turned}) {
      leg.Compute(q, k, gravity);
      // Link direction d(θ) = (−sin θ, 0, −cos θ); potential V = −Σ m γ·p,
      // so g = ∂V/∂q = Σ m c (γ_x cos θ − γ_z sin θ) over the links below
      // each joint (γ_y turns no joint about y): the motor sits on the thigh
      // 0.1 m down its axis.
      const auto f = [&](double theta) { return gravity.x() * std::cos(theta) - gravity.z() * std::sin(theta); };
      const Eigen::Vector2d expected(
          kM1 * kC1 * f(q[0]) + kMotor * kMotorAt * f(q[0]) + kM2 * (kL1 * f(q[0]) + kC2 * f(q[0] + q[1])),
          kM2 * kC2 * f(q[0] + q[1]));
      EXPECT_LT((k.g - expected).norm(), 1e-12) << "q = " << q.transpose() << ", gravity " << gravity.transpose();
    }
    const double s1 = std::sin(q[0]), s12 = std::sin(q[0] + q[1]);
    const Eigen::Vector3d foot(0.1 - kL1 * s1 - 0.3 * s12, 0.2, -kL1 * std::cos(q[0]) - 0.3 * std::cos(q[0] + q[1]));
    EXPECT_LT((k.p_WF - foot).norm(), 1e-15);
  }
}

TEST(UrdfLegTest, NoGravityGivesNoGravityTorques) {
  const UrdfLeg leg(UrdfDescription::FromString(TwoLinkUrdf()), "two_link", "base", "foot");
  LegKinematics k = leg.MakeKinematics();
  leg.Compute(Eigen::Vector2d(0.4, 0.7), k, Eigen::Vector3d::Zero());
  EXPECT_EQ(k.g, Eigen::Vector2d::Zero());
  EXPECT_THROW(leg.Compute(Eigen::Vector2d(0.4, 0.7), k, Eigen::Vector3d(0, NAN, 0)), std::invalid_argument);
}

TEST(UrdfLegTest, ContinuousAndPrismaticJointsAreRead) {
  const UrdfLeg continuous(UrdfDescription::FromString(TwoLinkUrdf("continuous")), "c", "base", "foot");
  EXPECT_EQ(continuous.q_min()[0], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(continuous.q_max()[0], std::numeric_limits<double>::infinity());
  const UrdfLeg prismatic(UrdfDescription::FromString(TwoLinkUrdf("prismatic")), "p", "base", "foot");
  LegKinematics k = prismatic.MakeKinematics();
  prismatic.Compute(Eigen::Vector2d(0.05, 0.0), k);
  EXPECT_LT((k.p_WF - Eigen::Vector3d(0.1, 0.25, -0.7)).norm(), 1e-15);  // the hip slides along +y
  std::mt19937 rng(14);
  for (int trial = 0; trial < 20; ++trial) {
    EXPECT_LT(testing::JacobianDifferenceError(prismatic, RandomConfiguration(prismatic, rng)), 1e-8);
  }
}

// Along a motion IK starts from the last sample's angles: a few Gauss–Newton
// steps from a seed near the solution reach the foot, on the seed's branch;
// a seed far away still ends at a solution (the other starts), and a seed
// of the wrong size or not finite is refused.
TEST(UrdfLegTest, InverseKinematicsFromASeedReachesTheFoot) {
  const Robot robot = LoadShipped(ShippedRobots()[0]);
  const LegModel& leg = robot.leg("LF");
  std::mt19937 rng(16);
  LegKinematics k = leg.MakeKinematics();
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(leg, rng);
    leg.Compute(q, k);
    const Eigen::Vector3d target = k.p_WF;
    const Eigen::VectorXd near = (q + Eigen::Vector3d(1e-3, -2e-3, 1e-3)).cwiseMax(leg.q_min()).cwiseMin(leg.q_max());
    const Eigen::VectorXd far = leg.q_min();
    for (const Eigen::VectorXd* seed : {&near, &far}) {
      const IkResult ik = leg.InverseKinematics(target, seed);
      ASSERT_TRUE(ik.ok()) << ik.message;
      EXPECT_TRUE(leg.WithinJointLimits(ik.q));
      leg.Compute(ik.q, k);
      EXPECT_LT((k.p_WF - target).norm(), 1e-10);
    }
    EXPECT_LT((leg.InverseKinematics(target, &near).q - q).norm(), 1e-6);  // the seed's branch
  }
  const Eigen::VectorXd short_seed = Eigen::Vector2d::Zero(), nan_seed = Eigen::Vector3d(0, NAN, 0);
  EXPECT_THROW((void)leg.InverseKinematics(Eigen::Vector3d(0.3, 0.2, -0.5), &short_seed), std::invalid_argument);
  EXPECT_THROW((void)leg.InverseKinematics(Eigen::Vector3d(0.3, 0.2, -0.5), &nan_seed), std::invalid_argument);
}

// Speed limits: the URDF's <limit velocity> (hyq.urdf: 12 rad/s), none
// where it is 0; a faster joint is named with both speeds.
TEST(UrdfLegTest, SpeedLimitsComeFromTheLimitsVelocity) {
  const Robot robot = LoadShipped(ShippedRobots()[0]);
  const LegModel& leg = robot.leg("RH");
  EXPECT_EQ(leg.qd_max(), Eigen::Vector3d::Constant(12.0));
  EXPECT_EQ(leg.SpeedLimitViolation(Eigen::Vector3d(12.0, -12.0, 3.0)), "");
  const auto* urdf = dynamic_cast<const UrdfLeg*>(&leg);
  ASSERT_NE(urdf, nullptr);
  EXPECT_EQ(leg.SpeedLimitViolation(Eigen::Vector3d(1.0, -12.5, 3.0), urdf->joint_names()),
            "joint 1 (rh_hfe_joint) turns at -12.5 rad/s, beyond its speed limit of 12 rad/s");
  EXPECT_THROW((void)leg.SpeedLimitViolation(Eigen::Vector2d::Zero()), std::invalid_argument);
  const UrdfLeg unlimited(
      UrdfDescription::FromString(TwoLinkUrdf("revolute", R"(<limit lower="-2" upper="2" effort="30" velocity="0"/>)")),
      "two", "base", "foot");
  EXPECT_EQ(unlimited.qd_max()[0], 1.0);
  EXPECT_EQ(unlimited.qd_max()[1], std::numeric_limits<double>::infinity());
  EXPECT_EQ(unlimited.SpeedLimitViolation(Eigen::Vector2d(0.5, 1e6)), "");
}

// Link masses that are not a mass, and a file that never ends, are
// refused naming the link or the file.
TEST(UrdfLegTest, BadMassesAndEndlessFilesAreRefused) {
  for (const char* mass : {"nan", "-1", "inf"}) {
    std::string urdf = TwoLinkUrdf();
    urdf.replace(urdf.find(R"(<mass value="2"/>)"), 17, std::string(R"(<mass value=")") + mass + R"("/>)");
    try {
      (void)UrdfDescription::FromString(urdf, "bad_mass.urdf");
      ADD_FAILURE() << "mass " << mass << " was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.find("link 'thigh' has mass") != std::string::npos ||
                  what.find("inertial element for Link [thigh]") != std::string::npos)
          << what;
    }
  }
  EXPECT_THROW((void)UrdfDescription::FromFile("/dev/zero"), std::invalid_argument);
}

TEST(UrdfLegTest, UnreachableFootReportsNloptAndTheResidual) {
  const Robot hyq = LoadShipped(ShippedRobots()[0]);
  const IkResult ik = hyq.leg("LF").InverseKinematics(Eigen::Vector3d(0.37, 0.2, -1.5));
  EXPECT_EQ(ik.status, IkStatus::kNotConverged);
  EXPECT_GT(ik.residual, 0.5);
  EXPECT_NE(ik.message.find("NLopt"), std::string::npos) << ik.message;
  EXPECT_NE(ik.message.find("residual"), std::string::npos) << ik.message;
}

TEST(UrdfLegTest, ComputeIsReentrantAcrossThreads) {
  const Robot hyq = LoadShipped(ShippedRobots()[0]);
  const LegModel& leg = hyq.leg("RH");
  const Eigen::Vector3d q(0.1, -0.5, 1.2);
  LegKinematics reference = leg.MakeKinematics();
  leg.Compute(q, reference);
  std::vector<double> errors(2, 0.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      LegKinematics k = leg.MakeKinematics();
      for (int i = 0; i < 2000; ++i) {
        leg.Compute(q, k);
        errors[t] = std::max(errors[t], (k.J_WF - reference.J_WF).norm() + (k.g - reference.g).norm());
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(errors, std::vector<double>(2, 0.0));
}

void ExpectInvalid(const std::function<void()>& make, const std::string& fragment) {
  try {
    make();
    ADD_FAILURE() << "no error; expected one mentioning '" << fragment << "'";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(UrdfLegTest, BadDescriptionsAreClearErrors) {
  ExpectInvalid([] { UrdfDescription::FromFile("/nonexistent/robot.urdf"); }, "cannot be read");
  ExpectInvalid([] { UrdfDescription::FromString("<robot name='x'><link name='a'>", "broken.urdf"); },
                "broken.urdf' is not a valid URDF");
  const UrdfDescription two_link = UrdfDescription::FromString(TwoLinkUrdf(), "two_link.urdf");
  ExpectInvalid([&] { UrdfLeg(two_link, "l", "base", "toe"); }, "no link 'toe' (links: ");
  ExpectInvalid([&] { UrdfLeg(two_link, "l", "thigh", "other_leg"); }, "is not below link 'thigh'");
  ExpectInvalid([&] { UrdfLeg(two_link, "l", "foot", "foot"); }, "same link");
  ExpectInvalid([&] { UrdfLeg(UrdfDescription::FromString(TwoLinkUrdf("floating")), "l", "base", "foot"); },
                "joint 'hip' is floating, planar");
  ExpectInvalid(
      [&] {
        UrdfLeg(UrdfDescription::FromString(
                    TwoLinkUrdf("revolute", R"(<limit lower="-2" upper="2" effort="0" velocity="1"/>)")),
                "l", "base", "foot");
      },
      "joint 'knee' needs a positive, finite effort limit");
  ExpectInvalid([&] { MakeUrdfRobot(two_link, "base", {}); }, "at least one foot");
}

}  // namespace
}  // namespace actpoly
