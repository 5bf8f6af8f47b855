#include "actpoly/wrench/stance_optimiser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "actpoly/legs/hyq.h"
#include "actpoly/wrench/wrench_polytopes.h"

namespace actpoly {
namespace {

constexpr double kMass = 85.0;

// HyQ on feet mirror-symmetric about the line y = 0.05 m of the world (the
// front and hind pairs at different x, so not symmetric fore and aft), its
// CoM on the body's own plane of symmetry. The body starts off that line.
class StanceOptimiserTest : public ::testing::Test {
 protected:
  static constexpr double kAxisY = 0.05;

  StandingRobot Standing(const Eigen::Vector3d& p_WCoM) const {
    StandingRobot standing{hyq_,
                           {{"LF", {0.33, kAxisY + 0.22, -0.55}},
                            {"RF", {0.33, kAxisY - 0.22, -0.55}},
                            {"LH", {-0.28, kAxisY + 0.22, -0.55}},
                            {"RH", {-0.28, kAxisY - 0.22, -0.55}}},
                           FrictionCone{}};
    standing.mass = kMass;
    standing.p_WCoM = p_WCoM;
    return standing;
  }

  static StanceOptimiserOptions Quick() {
    StanceOptimiserOptions options;
    options.tolerance = 1e-3;
    options.max_evaluations = 80;
    return options;
  }

  Robot hyq_ = MakeHyQ(Eigen::Vector3d(150, 150, 150));
  std::unique_ptr<ConversionBackend> dd_ = MakeBackend("dd");
};

TEST_F(StanceOptimiserTest, OnAMirrorSymmetricStanceTheOptimumIsOnTheAxis) {
  const StandingRobot standing = Standing(Eigen::Vector3d(0.04, 0.0, 0.0));
  const StanceOptimum optimum = OptimiseStance(standing, *dd_, Quick());
  EXPECT_TRUE(optimum.converged) << optimum.nlopt_status;
  EXPECT_NEAR(optimum.p_WCoM.y(), kAxisY, 2e-3) << optimum.p_WCoM.transpose();
  EXPECT_EQ(optimum.p_WCoM.z(), 0.0);  // the height was not optimised
  EXPECT_GT(optimum.margin_gain(), 0.0);
  EXPECT_LT(optimum.rejected, optimum.evaluations);
  EXPECT_EQ(optimum.q.size(), 4u);
  // A local maximum: 5 mm away in any of 8 directions is no better.
  const Eigen::Vector3d shift = optimum.p_WCoM - standing.p_WCoM;
  for (int k = 0; k < 8; ++k) {
    const double angle = k * std::atan(1.0);
    const Eigen::Vector3d step(5e-3 * std::cos(angle), 5e-3 * std::sin(angle), 0.0);
    EXPECT_LE(StaticMargin(standing, shift + step, *dd_), optimum.margin + 1e-6) << step.transpose();
  }
}

// The optimum's margin by a route of its own: the shifted feet through
// MakeRobotContacts, the FWP with another backend's force sets, Margin.
TEST_F(StanceOptimiserTest, TheReturnedMarginIsRecheckedFromScratch) {
  const StandingRobot standing = Standing(Eigen::Vector3d(-0.05, 0.0, 0.0));
  StanceOptimiserOptions options = Quick();
  options.optimise_height = true;
  const StanceOptimum optimum = OptimiseStance(standing, *dd_, options);
  ASSERT_TRUE(std::isfinite(optimum.margin));
  EXPECT_LE(std::abs(optimum.p_WCoM.z()), options.height_radius);
  const Eigen::Vector3d shift = optimum.p_WCoM - standing.p_WCoM;
  std::vector<FootContact> feet = standing.feet;
  for (FootContact& foot : feet) foot.p_WF -= shift;
  const std::unique_ptr<ConversionBackend> qhull = MakeBackend("qhull");
  const Stance stance(Contacts(MakeRobotContacts(hyq_, feet, FrictionCone{}, kDefaultGravity)), standing.p_WO, *qhull);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *qhull);
  ASSERT_EQ(fwp.status, ConversionStatus::kOk);
  const double margin = Margin(*fwp.h_rep, RequiredWrench(kMass, standing.p_WCoM, standing.p_WO)).margin;
  EXPECT_NEAR(optimum.margin, margin, 1e-6 * std::abs(margin));
  EXPECT_GE(optimum.margin, optimum.initial_margin);
}

TEST_F(StanceOptimiserTest, AFootOutOfReachHasMarginMinusInfinity) {
  const StandingRobot standing = Standing(Eigen::Vector3d::Zero());
  EXPECT_EQ(StaticMargin(standing, Eigen::Vector3d(0.0, 0.0, 0.5), *dd_), -INFINITY);
  EXPECT_GT(StaticMargin(standing, Eigen::Vector3d::Zero(), *dd_), 0.0);
}

TEST_F(StanceOptimiserTest, RejectsBadOptionsAndAnUnreachableStart) {
  StandingRobot standing = Standing(Eigen::Vector3d::Zero());
  StanceOptimiserOptions options;
  options.search_radius = -0.1;
  EXPECT_THROW((void)OptimiseStance(standing, *dd_, options), std::invalid_argument);
  options = {};
  options.max_evaluations = 0;
  EXPECT_THROW((void)OptimiseStance(standing, *dd_, options), std::invalid_argument);
  standing.feet[0].p_WF = Eigen::Vector3d(0.33, 0.22, -2.0);
  EXPECT_THROW((void)OptimiseStance(standing, *dd_), std::invalid_argument);
  standing = Standing(Eigen::Vector3d::Zero());
  standing.mass = 0.0;
  EXPECT_THROW((void)OptimiseStance(standing, *dd_), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
