#include "actpoly/motion/force_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/hyq.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

// HyQ's LF foot over a 9 × 9 grid around where it stands: cells out of its
// reach have no values; the middle cell is the stance itself, so its
// numbers are CheckStance's there; a foot pulled far in under the body
// holds less.
TEST(ForceMapTest, TheMiddleCellIsTheStanceAndUnreachableCellsHaveNoValue) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const char* names[] = {"LF", "RF", "LH", "RH"};
  std::vector<FootContact> feet;
  for (int i = 0; i < 4; ++i) feet.emplace_back(names[i], testing::HyQFeet()[i]);
  const Wrench w = RequiredWrench(85.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kDefaultGravity);
  const auto dd = MakeBackend("dd");
  const ForceMapGrid grid{testing::HyQFeet()[0], 0.3, 9};
  const ForceMap map = LegForceMap(hyq, "LF", feet, w, FrictionCone{}, grid, StanceCheckOptions{}, *dd);
  ASSERT_EQ(map.max_normal_force.rows(), 9);
  ASSERT_EQ(map.margin.cols(), 9);
  EXPECT_DOUBLE_EQ(map.x[4], grid.centre.x());
  EXPECT_DOUBLE_EQ(map.z[0], grid.centre.z() - 0.3);
  StanceCheckOptions options;
  options.max_normal_force = true;
  const SampleVerdict here = CheckStance(hyq, feet, w, FrictionCone{}, Eigen::Matrix3d::Identity(), options, *dd);
  EXPECT_EQ(map.max_normal_force(4, 4), here.max_normal_force[0]);
  EXPECT_EQ(map.margin(4, 4), here.margin);
  int reachable = 0;
  for (Eigen::Index r = 0; r < 9; ++r) {
    for (Eigen::Index c = 0; c < 9; ++c) {
      const bool has = !std::isnan(map.max_normal_force(r, c));
      EXPECT_EQ(has, !std::isnan(map.margin(r, c)));
      EXPECT_EQ(has, hyq.leg("LF").InverseKinematics(Eigen::Vector3d(map.x[c], grid.centre.y(), map.z[r])).ok());
      reachable += has;
      if (has) {
        EXPECT_GT(map.max_normal_force(r, c), 0.0);
      }
    }
  }
  EXPECT_GT(reachable, 20);
  EXPECT_LT(reachable, 81);
  EXPECT_THROW(LegForceMap(hyq, "XX", feet, w, FrictionCone{}, grid, StanceCheckOptions{}, *dd), std::invalid_argument);
  EXPECT_THROW(
      LegForceMap(hyq, "LF", feet, w, FrictionCone{}, ForceMapGrid{grid.centre, 0.3, 1}, StanceCheckOptions{}, *dd),
      std::invalid_argument);
  EXPECT_THROW(
      LegForceMap(hyq, "LF", feet, w, FrictionCone{}, ForceMapGrid{grid.centre, -1.0, 9}, StanceCheckOptions{}, *dd),
      std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
