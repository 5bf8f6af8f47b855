#include "actpoly/wrench/robot_stance.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "actpoly/legs/hyq.h"
#include "actpoly/legs/robot.h"
#include "actpoly/legs/torque_speed.h"
#include "actpoly/legs/urdf_leg.h"
#include "actpoly/wrench/actuation_polytope.h"

namespace actpoly {
namespace {

const Robot& HyQ() {
  static const Robot robot = MakeHyQ(HyQDefaultTorqueLimits());
  return robot;
}

std::string Message(const auto& call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "accepted";
}

TEST(RobotStanceTest, AFootAndTheJointAnglesThatPutItThereGiveOneContact) {
  const LegModel& leg = HyQ().leg("LF");
  const Eigen::Vector3d foot(0.35, 0.25, -0.55);
  const std::optional<RobotContact> by_position =
      MakeLegContact(leg, FootContact("LF", foot), FrictionCone{}, kDefaultGravity);
  ASSERT_TRUE(by_position);
  EXPECT_TRUE(by_position->kinematics.p_WF.isApprox(foot, 1e-9));
  const std::optional<RobotContact> by_angles =
      MakeLegContact(leg, FootContact::AtJointAngles("LF", by_position->q), FrictionCone{}, kDefaultGravity);
  ASSERT_TRUE(by_angles);
  EXPECT_TRUE(by_angles->contact.p_WC.isApprox(by_position->contact.p_WC, 1e-12));
  EXPECT_TRUE(by_angles->kinematics.J_WF.isApprox(by_position->kinematics.J_WF, 1e-12));
  EXPECT_TRUE(by_angles->contact.actuation.A().isApprox(by_position->contact.actuation.A(), 1e-12));
  EXPECT_TRUE(by_angles->contact.actuation.b().isApprox(by_position->contact.actuation.b(), 1e-12));
}

TEST(RobotStanceTest, LegGravityAndTorqueOverridesShiftTheActuationSet) {
  // The URDF HyQ has leg masses: g(q) moves the rows τ_min ≤ g − Jᵀ f ≤ τ_max.
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"RH", "rh_foot"}});
  const LegModel& leg = urdf.leg("RH");
  FootContact foot("RH", Eigen::Vector3d(-0.35, -0.25, -0.55));
  const RobotContact without = *MakeLegContact(leg, foot, FrictionCone{}, Eigen::Vector3d::Zero());
  const RobotContact with = *MakeLegContact(leg, foot, FrictionCone{}, kDefaultGravity);
  ASSERT_GT(with.kinematics.g.norm(), 0.1);
  EXPECT_TRUE(with.contact.actuation.A().isApprox(without.contact.actuation.A()));
  EXPECT_FALSE(with.contact.actuation.b().isApprox(without.contact.actuation.b()));
  foot.tau_max = 2.0 * leg.tau_max();
  foot.tau_min = 2.0 * leg.tau_min();
  const RobotContact doubled = *MakeLegContact(leg, foot, FrictionCone{}, Eigen::Vector3d::Zero());
  EXPECT_TRUE(doubled.contact.actuation.b().isApprox(2.0 * without.contact.actuation.b(), 1e-9));
}

TEST(RobotStanceTest, AMovingLegCarriesItsInertialTorques) {
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"LF", "lf_foot"}});
  const LegModel& leg = urdf.leg("LF");
  FootContact foot("LF", Eigen::Vector3d(0.35, 0.25, -0.55));
  const RobotContact still = *MakeLegContact(leg, foot, FrictionCone{}, kDefaultGravity);
  foot.qd = Eigen::Vector3d::Zero();
  foot.qdd = Eigen::Vector3d::Zero();
  const RobotContact at_rest = *MakeLegContact(leg, foot, FrictionCone{}, kDefaultGravity);
  EXPECT_EQ(at_rest.contact.actuation.b(), still.contact.actuation.b());  // the static analysis, bit for bit
  foot.qd = Eigen::Vector3d(1.0, -2.0, 3.0);
  foot.qdd = Eigen::Vector3d(20.0, 10.0, -30.0);
  const RobotContact moving = *MakeLegContact(leg, foot, FrictionCone{}, kDefaultGravity);
  EXPECT_TRUE(moving.contact.actuation.A().isApprox(still.contact.actuation.A()));
  // Rows [−J_jᵀ; J_jᵀ] f ≤ [τ_max − h; h − τ_min]_j: the pair of joint j
  // moves by ∓(h − g)_j, and keeps its width.
  const Eigen::VectorXd shift = moving.kinematics.h - moving.kinematics.g;
  ASSERT_GT(shift.norm(), 1e-3);
  const Eigen::VectorXd db = moving.contact.actuation.b() - still.contact.actuation.b();
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(db[2 * j] + db[2 * j + 1], 0.0, 1e-9);
  EXPECT_GT(db.cwiseAbs().maxCoeff(), 1e-3);
}

TEST(RobotStanceTest, TorqueSpeedCurvesGiveTheLimitsAtTheJointsSpeeds) {
  const LegModel& leg = HyQ().leg("LF");
  const Eigen::Vector3d p(0.35, 0.25, -0.55);
  const RobotContact still = *MakeLegContact(leg, FootContact("LF", p), FrictionCone{}, kDefaultGravity);
  // Curves whose static limit is the leg's own (HyQ's limits are symmetric).
  std::vector<TorqueSpeedCurve> curves;
  for (int j = 0; j < 3; ++j)
    curves.push_back(TorqueSpeedCurve::MotorLine(2.0 * leg.tau_max()[j], 12.0, leg.tau_max()[j]));
  FootContact foot = FootContact::AtJointAngles("LF", still.q);
  foot.torque_speed = curves;
  const RobotContact at_rest = *MakeLegContact(leg, foot, FrictionCone{}, kDefaultGravity);
  EXPECT_EQ(at_rest.contact.actuation.b(), still.contact.actuation.b());
  // The force polytope only shrinks as the joints turn faster: same rows,
  // right-hand sides no larger (the leg's h held at g, so that only the
  // limits move).
  Eigen::VectorXd last = at_rest.contact.actuation.b();
  for (const double speed : {2.0, 7.0, 11.0}) {
    Eigen::VectorXd tau_min, tau_max;
    TorqueLimitsAtSpeed(curves, Eigen::Vector3d(speed, -speed, speed), tau_min, tau_max);
    const HPolytope P = ActuationHRepresentation(still.kinematics.J_WF, still.kinematics.g, tau_min, tau_max);
    EXPECT_TRUE(P.A().isApprox(at_rest.contact.actuation.A()));
    EXPECT_TRUE((P.b().array() <= last.array() + 1e-12).all()) << speed;
    last = P.b();
  }
  EXPECT_LT(last.sum(), at_rest.contact.actuation.b().sum());
  // Faster than the motors can hold: no contact, and why.
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"LF", "lf_foot"}});
  std::vector<TorqueSpeedCurve> slow;  // no-load speed 6 rad/s, below the URDF's 12 rad/s speed limit
  for (int j = 0; j < 3; ++j)
    slow.push_back(TorqueSpeedCurve::MotorLine(2.0 * leg.tau_max()[j], 6.0, leg.tau_max()[j]));
  FootContact racing = FootContact::AtJointAngles("LF", still.q);
  racing.torque_speed = slow;
  racing.qd = Eigen::Vector3d(0.0, 10.0, 0.0);
  racing.qdd = Eigen::Vector3d::Zero();
  std::string why;
  EXPECT_FALSE(MakeLegContact(urdf.leg("LF"), racing, FrictionCone{}, kDefaultGravity, &why));
  EXPECT_NE(why.find("joint 1 at 10 rad/s turns faster than its motor holds"), std::string::npos) << why;
  // Beyond the joint's own speed limit (<limit velocity="12">): that reason.
  racing.qd = Eigen::Vector3d(0.0, 40.0, 0.0);
  EXPECT_FALSE(MakeLegContact(urdf.leg("LF"), racing, FrictionCone{}, kDefaultGravity, &why));
  EXPECT_EQ(why, "leg 'LF': joint 1 turns at 40 rad/s, beyond its speed limit of 12 rad/s");
}

TEST(RobotStanceTest, OutOfReachIsAnOutcomeAndBadArgumentsThrow) {
  const LegModel& leg = HyQ().leg("LF");
  std::string why;
  EXPECT_FALSE(
      MakeLegContact(leg, FootContact("LF", Eigen::Vector3d(0.35, 0.25, -1.5)), FrictionCone{}, kDefaultGravity, &why));
  EXPECT_FALSE(why.empty());
  EXPECT_NE(Message([&] {
              (void)MakeLegContact(leg, FootContact::AtJointAngles("LF", Eigen::Vector2d(0, 0)), FrictionCone{},
                                   kDefaultGravity);
            }).find("joint_positions"),
            std::string::npos);
  EXPECT_NE(Message([&] {
              (void)MakeLegContact(leg, FootContact::AtJointAngles("LF", Eigen::Vector3d(0, 0, 9)), FrictionCone{},
                                   kDefaultGravity);
            }).find("within"),
            std::string::npos);
  FootContact short_limits("LF", Eigen::Vector3d(0.35, 0.25, -0.55));
  short_limits.tau_max = Eigen::Vector2d(1, 1);
  EXPECT_NE(
      Message([&] { (void)MakeLegContact(leg, short_limits, FrictionCone{}, kDefaultGravity); }).find("3 entries"),
      std::string::npos);
}

TEST(RobotStanceTest, RobotContactsRefuseRepeatedAndUnknownLegs) {
  const std::vector<FootContact> twice{FootContact("LF", Eigen::Vector3d(0.35, 0.25, -0.55)),
                                       FootContact("LF", Eigen::Vector3d(0.35, 0.25, -0.5))};
  EXPECT_NE(Message([&] { (void)MakeRobotContacts(HyQ(), twice, FrictionCone{}, kDefaultGravity); }).find("twice"),
            std::string::npos);
  const std::vector<FootContact> unknown{FootContact("XX", Eigen::Vector3d(0.35, 0.25, -0.55))};
  EXPECT_NE(
      Message([&] { (void)MakeRobotContacts(HyQ(), unknown, FrictionCone{}, kDefaultGravity); }).find("no leg 'XX'"),
      std::string::npos);
  const std::vector<FootContact> far{FootContact("LF", Eigen::Vector3d(0.35, 0.25, -1.5))};
  EXPECT_FALSE(MaybeRobotContacts(HyQ(), far, FrictionCone{}, kDefaultGravity));
  EXPECT_THROW((void)MakeRobotContacts(HyQ(), far, FrictionCone{}, kDefaultGravity), std::invalid_argument);
  EXPECT_EQ(Contacts(MakeRobotContacts(HyQ(), {twice[0]}, FrictionCone{}, kDefaultGravity)).size(), 1u);
}

TEST(RobotStanceTest, ACopyOfTheKinematicsDoesNotShareTheLegsScratch) {
  const RobotContact contact = *MakeLegContact(HyQ().leg("LF"), FootContact("LF", Eigen::Vector3d(0.35, 0.25, -0.55)),
                                               FrictionCone{}, kDefaultGravity);
  const LegKinematics copy = contact.kinematics;
  EXPECT_TRUE(copy.J_WF.isApprox(contact.kinematics.J_WF));
  EXPECT_EQ(copy.workspace, nullptr);
}

// A scratch kinematics lends its storage and changes no bit: one of this
// leg's, another leg's (a URDF leg's KDL solvers then remade), or one of
// another size (ignored).
TEST(RobotStanceTest, AScratchKinematicsChangesNothing) {
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"LF", "lf_foot"}, {"RH", "rh_foot"}});
  const LegModel& lf = urdf.leg("LF");
  FootContact foot("LF", Eigen::Vector3d(0.35, 0.25, -0.55));
  foot.qd = Eigen::Vector3d(1.0, -2.0, 3.0);
  foot.qdd = Eigen::Vector3d(20.0, 10.0, -30.0);
  const RobotContact fresh = *MakeLegContact(lf, foot, FrictionCone{}, kDefaultGravity);
  LegKinematics own = lf.MakeKinematics(), other = urdf.leg("RH").MakeKinematics();
  LegKinematics wrong_size;
  for (LegKinematics* scratch : {&own, &other, &wrong_size}) {
    const RobotContact lent = *MakeLegContact(lf, foot, FrictionCone{}, kDefaultGravity, nullptr, scratch);
    EXPECT_EQ(lent.kinematics.p_WF, fresh.kinematics.p_WF);
    EXPECT_EQ(lent.kinematics.J_WF, fresh.kinematics.J_WF);
    EXPECT_EQ(lent.kinematics.h, fresh.kinematics.h);
    EXPECT_EQ(lent.contact.actuation.A(), fresh.contact.actuation.A());
    EXPECT_EQ(lent.contact.actuation.b(), fresh.contact.actuation.b());
  }
}

}  // namespace
}  // namespace actpoly
