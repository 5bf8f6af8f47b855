#include "actpoly/legs/torque_speed.h"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <stdexcept>
#include <string>

namespace actpoly {
namespace {

TEST(TorqueSpeedCurveTest, AMotorLineFallsWithSpeedAndIsCappedAtItsPeak) {
  // Stall 120 N·m, no-load 20 rad/s, peak 80 N·m: the peak binds up to 6.67 rad/s.
  const TorqueSpeedCurve motor = TorqueSpeedCurve::MotorLine(120.0, 20.0, 80.0);
  EXPECT_EQ(motor.Max(0.0), 80.0);
  EXPECT_EQ(motor.Max(5.0), 80.0);
  EXPECT_NEAR(motor.Max(10.0), 60.0, 1e-12);
  EXPECT_NEAR(motor.Max(20.0), 0.0, 1e-12);
  EXPECT_NEAR(motor.Max(25.0), -30.0, 1e-12);  // beyond no-load it must brake
  EXPECT_EQ(motor.Max(-50.0), 80.0);            // braking keeps the static limit
  EXPECT_NEAR(motor.Min(10.0), -80.0, 1e-12);
  EXPECT_NEAR(motor.Min(-10.0), -60.0, 1e-12);
}

TEST(TorqueSpeedCurveTest, ATableInterpolatesAndHoldsItsLastTorque) {
  const TorqueSpeedCurve table = TorqueSpeedCurve::Table({0.0, 10.0, 20.0}, {100.0, 100.0, 40.0});
  EXPECT_EQ(table.Max(0.0), 100.0);
  EXPECT_EQ(table.Max(10.0), 100.0);
  EXPECT_NEAR(table.Max(15.0), 70.0, 1e-12);
  EXPECT_EQ(table.Max(35.0), 40.0);
  EXPECT_NEAR(table.Min(-15.0), -70.0, 1e-12);
}

TEST(TorqueSpeedCurveTest, BadCurvesAreRefusedByName) {
  const auto message = [](const auto& make) {
    try {
      (void)make();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message([] { return TorqueSpeedCurve::MotorLine(0.0, 20.0, 80.0); }).find("stall_torque"),
            std::string::npos);
  EXPECT_NE(message([] { return TorqueSpeedCurve::MotorLine(100.0, NAN, 80.0); }).find("no_load_speed"),
            std::string::npos);
  EXPECT_NE(message([] { return TorqueSpeedCurve::Table({0.0, 1.0}, {5.0}); }).find("as many"), std::string::npos);
  EXPECT_NE(message([] { return TorqueSpeedCurve::Table({1.0}, {5.0}); }).find("speeds[0]"), std::string::npos);
  EXPECT_NE(message([] { return TorqueSpeedCurve::Table({0.0, 2.0, 2.0}, {5, 4, 3}); }).find("speeds[2]"),
            std::string::npos);
  EXPECT_NE(message([] { return TorqueSpeedCurve::Table({0.0, 2.0}, {5, 6}); }).find("torques[1]"),
            std::string::npos);
  Eigen::VectorXd lo, hi;
  EXPECT_THROW(TorqueLimitsAtSpeed({TorqueSpeedCurve::MotorLine(1, 1, 1)}, Eigen::Vector2d::Zero(), lo, hi),
               std::invalid_argument);
}

// Whatever the curve, the torque box at a speed lies inside the box at any
// slower speed of the same sign, and at rest it is the static box.
RC_GTEST_PROP(TorqueSpeedCurveTest, TheTorqueBoxOnlyShrinksAsTheSpeedGrows, ()) {
  const double stall = *rc::gen::inRange(1, 1000) * 0.5, no_load = *rc::gen::inRange(1, 400) * 0.1,
               peak = *rc::gen::inRange(1, 1000) * 0.5;
  std::vector<double> speeds{0.0}, torques{*rc::gen::inRange(1, 500) * 1.0};
  for (int k = *rc::gen::inRange(0, 5); k > 0; --k) {
    speeds.push_back(speeds.back() + *rc::gen::inRange(1, 100) * 0.1);
    torques.push_back(torques.back() * *rc::gen::inRange(0, 101) / 100.0);
  }
  for (const TorqueSpeedCurve& curve :
       {TorqueSpeedCurve::MotorLine(stall, no_load, peak), TorqueSpeedCurve::Table(speeds, torques)}) {
    const double slow = *rc::gen::inRange(0, 600) * 0.1;
    const double fast = slow + *rc::gen::inRange(0, 600) * 0.1;
    for (const double sign : {1.0, -1.0}) {
      RC_ASSERT(curve.Max(sign * fast) <= curve.Max(sign * slow));
      RC_ASSERT(curve.Min(sign * fast) >= curve.Min(sign * slow));
    }
    RC_ASSERT(curve.Min(0.0) == -curve.Max(0.0));
  }
}

}  // namespace
}  // namespace actpoly
