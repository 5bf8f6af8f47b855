#include "actpoly/wrench/feasible_region.h"

#include <gtest/gtest.h>

#include "actpoly/legs/hyq.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

constexpr double kHyQMass = 85.0;
constexpr double kHeight = 0.0;  // the CoM at the base origin's height

RegionQuery HyQQuery() { return RegionQuery{kHyQMass, kHeight, kDefaultGravity}; }

// Every vertex of X is within tol of a vertex of Y and the counts agree.
::testing::AssertionResult SamePolygon(const Region& X, const Region& Y, double tol) {
  if (X.vertices.cols() != Y.vertices.cols()) {
    return ::testing::AssertionFailure() << X.vertices.cols() << " vs " << Y.vertices.cols() << " vertices:\n"
                                         << X.vertices << "\nvs\n"
                                         << Y.vertices;
  }
  for (Eigen::Index i = 0; i < X.vertices.cols(); ++i) {
    double best = INFINITY;
    for (Eigen::Index j = 0; j < Y.vertices.cols(); ++j) best = std::min(best, (X.vertices.col(i) - Y.vertices.col(j)).norm());
    if (best > tol) return ::testing::AssertionFailure() << "vertex " << X.vertices.col(i).transpose() << " is " << best << " m away";
  }
  return ::testing::AssertionSuccess();
}

bool Feasible(const Stance& stance, const Eigen::Vector2d& xy) {
  return ContainsLifted(stance, RequiredWrench(kHyQMass, Eigen::Vector3d(xy.x(), xy.y(), kHeight), stance.p_WO()))
      .feasible;
}

bool InsidePolygon(const Region& region, const Eigen::Vector2d& p, double tol) {
  const Eigen::Index n = region.vertices.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d a = region.vertices.col(i), b = region.vertices.col((i + 1) % n);
    const Eigen::Vector2d e = b - a;
    if (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) < -tol * e.norm()) return false;
  }
  return true;
}

class HyQRegionTest : public ::testing::Test {
 protected:
  std::unique_ptr<ConversionBackend> dd_ = MakeBackend("dd");
};

TEST_F(HyQRegionTest, PreimageAndProjectionGiveTheSamePolygon) {
  const Stance stance = testing::HyQStance(4, *dd_);
  struct Kind {
    const char* name;
    Conversion wrench_set;
    ContactLimits limits;
  };
  const Kind kinds[] = {{"feasible", ComputeFWP(stance, SumMethod::kStructured, *dd_), ContactLimits::kFrictionAndActuation},
                        {"support", ComputeCWC(stance, *dd_), ContactLimits::kFrictionOnly},
                        {"actuation", ComputeAWP(stance, SumMethod::kZonotope, *dd_), ContactLimits::kActuationOnly}};
  for (const Kind& kind : kinds) {
    ASSERT_TRUE(kind.wrench_set.succeeded()) << kind.name;
    const Region preimage = RegionByPreimage(*kind.wrench_set.h_rep, stance.p_WO(), HyQQuery(), *dd_);
    const Region projection = RegionByProjection(stance, kind.limits, HyQQuery());
    ASSERT_EQ(preimage.status, Region::Status::kOk) << kind.name << ": " << preimage.message;
    ASSERT_EQ(projection.status, Region::Status::kOk) << kind.name << ": " << projection.message;
    EXPECT_GE(preimage.vertices.cols(), 3) << kind.name;
    EXPECT_TRUE(SamePolygon(preimage, projection, 1e-6)) << kind.name;
    EXPECT_NEAR(preimage.area, projection.area, 1e-6 * preimage.area) << kind.name;
  }
}

TEST_F(HyQRegionTest, VerticesAreFeasibleAndAMillimetreOutIsNot) {
  const Stance stance = testing::HyQStance(4, *dd_);
  const Region region = RegionByProjection(stance, ContactLimits::kFrictionAndActuation, HyQQuery());
  ASSERT_EQ(region.status, Region::Status::kOk);
  Eigen::Vector2d centre = region.vertices.rowwise().mean();
  for (Eigen::Index i = 0; i < region.vertices.cols(); ++i) {
    const Eigen::Vector2d v = region.vertices.col(i);
    EXPECT_TRUE(Feasible(stance, centre + (1 - 1e-7) * (v - centre))) << v.transpose();
    EXPECT_FALSE(Feasible(stance, v + 1e-3 * (v - centre).normalized())) << v.transpose();
  }
}

TEST_F(HyQRegionTest, SupportRegionContainsTheFeasibleRegion) {
  const Stance stance = testing::HyQStance(4, *dd_);
  const Region feasible = RegionByProjection(stance, ContactLimits::kFrictionAndActuation, HyQQuery());
  const Region support = RegionByProjection(stance, ContactLimits::kFrictionOnly, HyQQuery());
  ASSERT_EQ(feasible.status, Region::Status::kOk);
  ASSERT_EQ(support.status, Region::Status::kOk);
  for (Eigen::Index i = 0; i < feasible.vertices.cols(); ++i) {
    EXPECT_TRUE(InsidePolygon(support, feasible.vertices.col(i), 1e-7));
  }
  EXPECT_LT(feasible.area, support.area);
}

TEST_F(HyQRegionTest, LargeTorqueLimitsGiveTheSupportRegion) {
  const Robot strong = MakeHyQ(Eigen::Vector3d(1e5, 1e5, 1e5));
  std::vector<FootContact> feet;
  const char* names[] = {"LF", "RF", "LH", "RH"};
  for (int i = 0; i < 4; ++i) feet.push_back({names[i], testing::HyQFeet()[i], std::nullopt});
  const Stance stance(Contacts(MakeRobotContacts(strong, feet, FrictionCone{}, true)), Eigen::Vector3d::Zero(), *dd_);
  const Region feasible = RegionByProjection(stance, ContactLimits::kFrictionAndActuation, HyQQuery());
  const Region support = RegionByProjection(stance, ContactLimits::kFrictionOnly, HyQQuery());
  ASSERT_EQ(feasible.status, Region::Status::kOk);
  EXPECT_TRUE(SamePolygon(feasible, support, 1e-6));
}

TEST_F(HyQRegionTest, LargeFrictionConvergesInsideTheActuationRegion) {
  // With μ → ∞ only the actuation limits and f·n ≥ 0 remain. The cone still
  // asks for pushing feet, which the actuation region does not (its CoM may
  // lie beyond the feet, held by pulling legs): the limit lies inside it.
  FrictionCone grippy, grippier;
  grippy.mu = 1e4;
  grippier.mu = 1e6;
  const Region at_1e4 = RegionByProjection(testing::HyQStance(4, *dd_, grippy),
                                           ContactLimits::kFrictionAndActuation, HyQQuery());
  const Region at_1e6 = RegionByProjection(testing::HyQStance(4, *dd_, grippier),
                                           ContactLimits::kFrictionAndActuation, HyQQuery());
  const Region actuation =
      RegionByProjection(testing::HyQStance(4, *dd_), ContactLimits::kActuationOnly, HyQQuery());
  ASSERT_EQ(at_1e4.status, Region::Status::kOk);
  ASSERT_EQ(at_1e6.status, Region::Status::kOk);
  ASSERT_EQ(actuation.status, Region::Status::kOk);
  EXPECT_NEAR(at_1e4.area, at_1e6.area, 1e-3 * at_1e6.area);
  for (Eigen::Index i = 0; i < at_1e6.vertices.cols(); ++i) {
    EXPECT_TRUE(InsidePolygon(actuation, at_1e6.vertices.col(i), 1e-7));
  }
}

TEST_F(HyQRegionTest, TooHeavyARobotHasAnEmptyRegion) {
  const Stance stance = testing::HyQStance(4, *dd_);
  RegionQuery heavy = HyQQuery();
  heavy.mass = 5000.0;
  EXPECT_EQ(RegionByProjection(stance, ContactLimits::kFrictionAndActuation, heavy).status, Region::Status::kEmpty);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd_);
  EXPECT_EQ(RegionByPreimage(*fwp.h_rep, stance.p_WO(), heavy, *dd_).status, Region::Status::kEmpty);
  RegionQuery bad = HyQQuery();
  bad.mass = -1.0;
  EXPECT_THROW((void)RegionByProjection(stance, ContactLimits::kFrictionOnly, bad), std::invalid_argument);
}

TEST_F(HyQRegionTest, TwoFeetGiveASegmentOrLess) {
  // On two feet the CoM must lie over the line between them: the region is a
  // segment (both routes).
  const Stance stance = testing::HyQStance(2, *dd_);
  const Region projection = RegionByProjection(stance, ContactLimits::kFrictionOnly, HyQQuery());
  const Region preimage = RegionByPreimage(*ComputeCWC(stance, *dd_).h_rep, stance.p_WO(), HyQQuery(), *dd_);
  ASSERT_EQ(projection.status, Region::Status::kOk) << projection.message;
  ASSERT_EQ(preimage.status, Region::Status::kOk) << preimage.message;
  EXPECT_EQ(projection.vertices.cols(), 2);
  EXPECT_TRUE(SamePolygon(preimage, projection, 1e-6));
  EXPECT_EQ(projection.area, 0.0);
}

}  // namespace
}  // namespace actpoly
