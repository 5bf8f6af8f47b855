#include "actpoly/legs/callback_leg.h"

#include <gtest/gtest.h>

#include <random>

#include "actpoly/legs/hyq.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

/** A planar two-link leg in the xz plane (links 0.4 and 0.3 m, point masses
 * at the link ends) — small enough to compute by hand. */
CallbackLeg MakeTwoLinkLeg() {
  constexpr double l1 = 0.4, l2 = 0.3;
  auto position = [](const Eigen::VectorXd& q) -> Eigen::Vector3d {
    return {l1 * std::sin(q[0]) + l2 * std::sin(q[0] + q[1]), 0.0, -l1 * std::cos(q[0]) - l2 * std::cos(q[0] + q[1])};
  };
  auto jacobian = [](const Eigen::VectorXd& q) -> Eigen::MatrixXd {
    Eigen::MatrixXd J(3, 2);
    J << l1 * std::cos(q[0]) + l2 * std::cos(q[0] + q[1]), l2 * std::cos(q[0] + q[1]), 0, 0,
        l1 * std::sin(q[0]) + l2 * std::sin(q[0] + q[1]), l2 * std::sin(q[0] + q[1]);
    return J;
  };
  return CallbackLeg("two_link", position, jacobian, Eigen::Vector2d(-1.5, 0.1), Eigen::Vector2d(1.5, 2.5),
                     Eigen::Vector2d(-20, -20), Eigen::Vector2d(20, 20));
}

TEST(CallbackLegTest, ComputeReturnsTheCallbacksValues) {
  const CallbackLeg leg = MakeTwoLinkLeg();
  LegKinematics k = leg.MakeKinematics();
  leg.Compute(Eigen::Vector2d(0, 0.5), k);
  EXPECT_NEAR(k.p_WF.x(), 0.3 * std::sin(0.5), 1e-15);
  EXPECT_NEAR(k.J_WF(0, 1), 0.3 * std::cos(0.5), 1e-15);
  EXPECT_EQ(k.g, Eigen::Vector2d::Zero());
  // It knows only its foot: its links are the foot alone.
  const Eigen::Matrix3Xd links = leg.LinkPoints(Eigen::Vector2d(0, 0.5));
  ASSERT_EQ(links.cols(), 1);
  EXPECT_EQ(links.col(0), k.p_WF);
}

TEST(CallbackLegTest, NumericalInverseKinematicsRoundTrips) {
  const CallbackLeg leg = MakeTwoLinkLeg();
  LegKinematics k = leg.MakeKinematics();
  std::mt19937 rng(1);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector2d q(std::uniform_real_distribution<double>(-1.2, 1.2)(rng),
                            std::uniform_real_distribution<double>(0.3, 2.2)(rng));
    leg.Compute(q, k);
    const IkResult ik = leg.InverseKinematics(k.p_WF);
    ASSERT_TRUE(ik.ok()) << ik.message;
    EXPECT_LT(ik.residual, 1e-10);
    EXPECT_TRUE(leg.WithinJointLimits(ik.q));
  }
}

TEST(CallbackLegTest, HyQThroughCallbacksMatchesTheAnalyticModel) {
  const HyQLeg hyq(HyQLegName::kRH, HyQDefaultTorqueLimits());
  const std::shared_ptr<CallbackLeg> callbacks = testing::HyQThroughCallbacks(HyQLegName::kRH);
  CallbackLeg& leg = *callbacks;
  leg.set_ik_seed(Eigen::Vector3d(0, -0.7, 1.4));
  const Eigen::Vector3d target(-0.35, -0.25, -0.55);
  const IkResult numeric = leg.InverseKinematics(target);
  const IkResult analytic = hyq.InverseKinematics(target);
  ASSERT_TRUE(numeric.ok()) << numeric.message;
  ASSERT_TRUE(analytic.ok()) << analytic.message;
  EXPECT_LT((numeric.q - analytic.q).norm(), 1e-8);
}

TEST(CallbackLegTest, UnreachableFootReportsTheResidual) {
  const CallbackLeg leg = MakeTwoLinkLeg();
  const IkResult ik = leg.InverseKinematics(Eigen::Vector3d(0, 0, -2.0));
  EXPECT_EQ(ik.status, IkStatus::kNotConverged);
  EXPECT_GT(ik.residual, 1.0);
  EXPECT_NE(ik.message.find("residual"), std::string::npos);
}

TEST(CallbackLegTest, BadCallbacksAndLimitsAreErrors) {
  auto bad_jacobian = [](const Eigen::VectorXd&) -> Eigen::MatrixXd { return Eigen::MatrixXd::Zero(2, 2); };
  auto position = [](const Eigen::VectorXd&) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); };
  const CallbackLeg leg("bad", position, bad_jacobian, Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1),
                        Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  LegKinematics k = leg.MakeKinematics();
  EXPECT_THROW(leg.Compute(Eigen::Vector2d(0, 0), k), std::invalid_argument);
  EXPECT_THROW(CallbackLeg("x", position, nullptr, Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1),
                           Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)),
               std::invalid_argument);
  // τ_min > τ_max
  EXPECT_THROW(CallbackLeg("x", position, bad_jacobian, Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1),
                           Eigen::Vector2d(2, -1), Eigen::Vector2d(1, 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
