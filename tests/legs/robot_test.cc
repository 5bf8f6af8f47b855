#include "actpoly/legs/robot.h"

#include <gtest/gtest.h>

#include "actpoly/legs/hyq.h"

namespace actpoly {
namespace {

TEST(RobotTest, HyQHasFourNamedLegs) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  EXPECT_EQ(hyq.num_legs(), 4);
  EXPECT_EQ(hyq.leg("LH").name(), "LH");
  EXPECT_EQ(hyq.leg("RF").tau_max(), HyQDefaultTorqueLimits());
  EXPECT_DOUBLE_EQ(hyq.mass(), 85.0);
}

TEST(RobotTest, UnknownLegListsTheKnownOnes) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  try {
    (void)hyq.leg("XX");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("LF, RF, LH, RH"), std::string::npos) << e.what();
  }
}

// Other torque limits for some legs: those legs are copies with the new
// limits and the same kinematics, IK and speed limits; the others and the
// original robot are unchanged; bad limits name the leg and the entry.
TEST(RobotTest, WithTorqueLimitsChangesOnlyTheLimitsOfTheLegsNamed) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const TorqueLimits lf{Eigen::Vector3d(-30, -60, -45), Eigen::Vector3d(20, 60, 50)};
  const Robot limited = WithTorqueLimits(hyq, {{"LF", lf}});
  EXPECT_EQ(limited.name(), hyq.name());
  EXPECT_EQ(limited.mass(), hyq.mass());
  EXPECT_EQ(limited.leg("LF").tau_min(), lf.tau_min);
  EXPECT_EQ(limited.leg("LF").tau_max(), lf.tau_max);
  EXPECT_EQ(hyq.leg("LF").tau_max(), HyQDefaultTorqueLimits());
  EXPECT_EQ(limited.legs()[1], hyq.legs()[1]);  // RF shared as it was
  const Eigen::Vector3d q(0.1, 0.6, -1.3);
  LegKinematics a = hyq.leg("LF").MakeKinematics(), b = limited.leg("LF").MakeKinematics();
  hyq.leg("LF").Compute(q, a);
  limited.leg("LF").Compute(q, b);
  EXPECT_EQ(a.p_WF, b.p_WF);
  EXPECT_EQ(a.J_WF, b.J_WF);
  EXPECT_EQ(limited.leg("LF").q_min(), hyq.leg("LF").q_min());
  EXPECT_EQ(limited.leg("LF").InverseKinematics(a.p_WF).q, hyq.leg("LF").InverseKinematics(a.p_WF).q);
  const auto message = [&](const std::map<std::string, TorqueLimits>& limits) {
    try {
      (void)WithTorqueLimits(hyq, limits);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"XX", lf}}).find("no leg 'XX'"), std::string::npos);
  EXPECT_NE(message({{"RH", {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)}}}).find("leg 'RH': tau_min"),
            std::string::npos)
      << message({{"RH", {Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)}}});
  const std::string inverted = message({{"LH", {Eigen::Vector3d(0, 10, 0), Eigen::Vector3d(1, 1, 1)}}});
  EXPECT_NE(inverted.find("leg 'LH'"), std::string::npos) << inverted;
  EXPECT_NE(inverted.find("tau_min"), std::string::npos) << inverted;
}

TEST(RobotTest, DuplicateLegNamesAreRejected) {
  auto lf = std::make_shared<HyQLeg>(HyQLegName::kLF, HyQDefaultTorqueLimits());
  EXPECT_THROW(Robot("twins", {lf, lf}, 1.0), std::invalid_argument);
  EXPECT_THROW(Robot("heavy", {lf}, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
