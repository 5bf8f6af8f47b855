#include "actpoly/legs/hyq.h"

#include <gtest/gtest.h>

#include <random>

#include "leg_checks.h"

namespace actpoly {
namespace {

constexpr HyQLegName kLegs[] = {HyQLegName::kLF, HyQLegName::kRF, HyQLegName::kLH, HyQLegName::kRH};

using testing::RandomConfiguration;

TEST(HyQLegTest, StraightLegHangsBelowTheHaaAxis) {
  for (HyQLegName name : kLegs) {
    const HyQLeg leg(name, HyQDefaultTorqueLimits());
    LegKinematics k = leg.MakeKinematics();
    leg.Compute(Eigen::Vector3d::Zero(), k);
    const Eigen::Vector3d expected =
        leg.p_WHaa() - Eigen::Vector3d(0, 0, HyQGeometry::kHaaToHfe + HyQGeometry::kUpperLeg + HyQGeometry::kLowerLeg);
    EXPECT_LT((k.p_WF - expected).norm(), 1e-15) << ToString(name);
  }
}

TEST(HyQLegTest, PositiveHaaMovesTheFootTowardsTheMidline) {
  for (HyQLegName name : kLegs) {
    const HyQLeg leg(name, HyQDefaultTorqueLimits());
    LegKinematics k = leg.MakeKinematics();
    leg.Compute(Eigen::Vector3d(0.3, 0, 0), k);
    EXPECT_LT(std::abs(k.p_WF.y()), std::abs(leg.p_WHaa().y())) << ToString(name);
  }
}

TEST(HyQLegTest, FrontKneesBendBackwardsHindKneesForwards) {
  // At the nominal stance the knee sits behind the foot on the front legs.
  const HyQLeg lf(HyQLegName::kLF, HyQDefaultTorqueLimits());
  const HyQLeg lh(HyQLegName::kLH, HyQDefaultTorqueLimits());
  EXPECT_LT(lf.q_max()[2], 0.0);
  EXPECT_GT(lh.q_min()[2], 0.0);
  const IkResult front = lf.InverseKinematics(Eigen::Vector3d(0.3735, 0.207, -0.55));
  const IkResult hind = lh.InverseKinematics(Eigen::Vector3d(-0.3735, 0.207, -0.55));
  ASSERT_TRUE(front.ok()) << front.message;
  ASSERT_TRUE(hind.ok()) << hind.message;
  EXPECT_GT(front.q[1], 0.0);  // thigh swung back, knee behind
  EXPECT_LT(hind.q[1], 0.0);
}

TEST(HyQLegTest, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(4);
  for (HyQLegName name : kLegs) {
    const HyQLeg leg(name, HyQDefaultTorqueLimits());
    for (int trial = 0; trial < 50; ++trial) {
      EXPECT_LT(testing::JacobianDifferenceError(leg, RandomConfiguration(leg, rng)), 1e-8) << ToString(name);
    }
  }
}

TEST(HyQLegTest, InverseKinematicsRoundTripsAtRandomConfigurations) {
  std::mt19937 rng(5);
  for (HyQLegName name : kLegs) {
    const HyQLeg leg(name, HyQDefaultTorqueLimits());
    LegKinematics k = leg.MakeKinematics();
    int solved = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::VectorXd q = RandomConfiguration(leg, rng);
      leg.Compute(q, k);
      const IkResult ik = leg.InverseKinematics(k.p_WF);
      // The documented branch: foot below the HAA axis; random q may put it above.
      const Eigen::Vector3d d = k.p_WF - leg.p_WHaa();
      const double phi = (name == HyQLegName::kLF || name == HyQLegName::kLH ? -1.0 : 1.0) * q[0];
      const double v_z = -d.y() * std::sin(phi) + d.z() * std::cos(phi);
      if (v_z >= -HyQGeometry::kHaaToHfe) continue;
      ASSERT_TRUE(ik.ok()) << ToString(name) << ": " << ik.message;
      EXPECT_LT((ik.q - q).norm(), 1e-9) << ToString(name);
      EXPECT_LT(ik.residual, 1e-12);
      ++solved;
    }
    EXPECT_GT(solved, 100) << ToString(name);
  }
}

TEST(HyQLegTest, UnreachableFootSaysOutOfReachWithTheDistance) {
  const HyQLeg leg(HyQLegName::kRF, HyQDefaultTorqueLimits());
  const IkResult ik = leg.InverseKinematics(Eigen::Vector3d(0.3735, -0.207, -1.5));
  EXPECT_EQ(ik.status, IkStatus::kOutOfReach);
  EXPECT_NE(ik.message.find("reachable range"), std::string::npos) << ik.message;
}

TEST(HyQLegTest, FootBehindTheJointRangeSaysOutsideJointLimits) {
  const HyQLeg leg(HyQLegName::kLF, HyQDefaultTorqueLimits());
  // Reachable, but only with the hip swung far forward beyond HFE's −0.87 rad.
  const IkResult ik = leg.InverseKinematics(Eigen::Vector3d(0.3735 + 0.6, 0.207, -0.2));
  EXPECT_EQ(ik.status, IkStatus::kOutsideJointLimits);
  EXPECT_NE(ik.message.find("joint limits"), std::string::npos) << ik.message;
}

TEST(HyQLegTest, BadInputIsRejectedWithTheArgumentNamed) {
  const HyQLeg leg(HyQLegName::kLH, HyQDefaultTorqueLimits());
  LegKinematics k = leg.MakeKinematics();
  EXPECT_THROW(leg.Compute(Eigen::Vector3d(0, std::nan(""), 0), k), std::invalid_argument);
  EXPECT_THROW(leg.Compute(Eigen::Vector2d(0, 0), k), std::invalid_argument);
  EXPECT_THROW(leg.InverseKinematics(Eigen::Vector3d(0, 0, INFINITY)), std::invalid_argument);
  EXPECT_THROW(HyQLeg(HyQLegName::kLF, Eigen::Vector3d(50, -1, 100)), std::invalid_argument);
  try {
    leg.Compute(Eigen::Vector3d(0, std::nan(""), 0), k);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("q("), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace actpoly
