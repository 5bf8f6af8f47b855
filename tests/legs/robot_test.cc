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

TEST(RobotTest, DuplicateLegNamesAreRejected) {
  auto lf = std::make_shared<HyQLeg>(HyQLegName::kLF, HyQDefaultTorqueLimits());
  EXPECT_THROW(Robot("twins", {lf, lf}, 1.0), std::invalid_argument);
  EXPECT_THROW(Robot("heavy", {lf}, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
