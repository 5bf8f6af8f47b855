#include "actpoly/wrench/feasible_region.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "actpoly/legs/hyq.h"
#include "actpoly/wrench/internal/stance_summands.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

constexpr double kHyQMass = 85.0;
constexpr double kHeight = 0.0;  // the CoM at the base origin's height

RegionQuery HyQQuery() { return RegionQuery{kHyQMass, kHeight, kDefaultGravity}; }

// The vertices of a polygon without those within tol of the segment joining
// their neighbours: what two routes, each exact to tol, can both resolve.
Eigen::Matrix2Xd Resolved(const Eigen::Matrix2Xd& vertices, double tol) {
  std::vector<Eigen::Vector2d> p;
  for (Eigen::Index i = 0; i < vertices.cols(); ++i) p.push_back(vertices.col(i));
  for (size_t i = 0; p.size() > 2 && i < p.size();) {
    const Eigen::Vector2d a = p[(i + p.size() - 1) % p.size()], c = p[(i + 1) % p.size()];
    const Eigen::Vector2d e = c - a;
    const double off = std::abs(e.x() * (p[i].y() - a.y()) - e.y() * (p[i].x() - a.x())) / std::max(e.norm(), 1e-300);
    if (off <= tol) {
      p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
      i = 0;
    } else {
      ++i;
    }
  }
  Eigen::Matrix2Xd out(2, static_cast<Eigen::Index>(p.size()));
  for (size_t i = 0; i < p.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = p[i];
  return out;
}

// Every vertex of X is within tol of a vertex of Y and the counts agree, once
// vertices within tol of their neighbours' segment are dropped.
::testing::AssertionResult SamePolygon(const Region& X_region, const Region& Y_region, double tol) {
  Region X = X_region, Y = Y_region;
  X.vertices = Resolved(X.vertices, tol);
  Y.vertices = Resolved(Y.vertices, tol);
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

// The largest distance from a vertex of X to the boundary of Y.
double FarthestVertex(const Region& X, const Region& Y) {
  double farthest = 0.0;
  const Eigen::Index n = Y.vertices.cols();
  for (Eigen::Index i = 0; i < X.vertices.cols(); ++i) {
    const Eigen::Vector2d p = X.vertices.col(i);
    double nearest = INFINITY;
    for (Eigen::Index j = 0; j < n; ++j) {
      const Eigen::Vector2d a = Y.vertices.col(j), e = Y.vertices.col((j + 1) % n) - a;
      const double t = e.squaredNorm() > 0.0 ? std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
      nearest = std::min(nearest, (a + t * e - p).norm());
    }
    farthest = std::max(farthest, nearest);
  }
  return farthest;
}

double Perimeter(const Region& X) {
  double length = 0.0;
  for (Eigen::Index i = 0; i < X.vertices.cols(); ++i) {
    length += (X.vertices.col((i + 1) % X.vertices.cols()) - X.vertices.col(i)).norm();
  }
  return length;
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

class FeasibleRegionTest : public ::testing::Test {
 protected:
  std::unique_ptr<ConversionBackend> dd_ = MakeBackend("dd");
};

TEST_F(FeasibleRegionTest, PreimageAndProjectionGiveTheSamePolygon) {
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

// The stance's preimage walks only the facets the CoM plane crosses: the
// same polygon as the whole H-rep's preimage and the projection, from facets
// that are rows of the whole FWP, one per edge.
TEST_F(FeasibleRegionTest, PreimageFromTheStanceWalksTheSectionToTheSamePolygon) {
  for (const int legs : {3, 4}) {
    const Stance stance = testing::HyQStance(legs, *dd_);
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd_);
    ASSERT_TRUE(fwp.succeeded());
    for (const ContactLimits limits :
         {ContactLimits::kFrictionAndActuation, ContactLimits::kActuationOnly, ContactLimits::kFrictionOnly}) {
      const Region section = RegionByPreimage(stance, limits, HyQQuery(), *dd_);
      const Region projection = RegionByProjection(stance, limits, HyQQuery());
      ASSERT_EQ(section.status, Region::Status::kOk) << legs << " legs: " << section.message;
      EXPECT_TRUE(section.message.empty()) << legs << " legs: " << section.message;
      EXPECT_TRUE(SamePolygon(section, projection, 1e-6)) << legs << " legs, limits " << static_cast<int>(limits);
    }
    const Region whole = RegionByPreimage(*fwp.h_rep, stance.p_WO(), HyQQuery(), *dd_);
    EXPECT_TRUE(SamePolygon(RegionByPreimage(stance, ContactLimits::kFrictionAndActuation, HyQQuery(), *dd_), whole,
                            1e-9));

    const Wrench w0 = RequiredWrench(kHyQMass, Eigen::Vector3d(0.0, 0.0, kHeight), stance.p_WO());
    Eigen::Matrix<double, 6, 2> M = Eigen::Matrix<double, 6, 2>::Zero();
    const Eigen::Vector3d force = -kHyQMass * kDefaultGravity;
    M.block<3, 1>(3, 0) = Eigen::Vector3d::UnitX().cross(force);
    M.block<3, 1>(3, 1) = Eigen::Vector3d::UnitY().cross(force);
    // A normal at the region's vertex: the row of the whole FWP tightest there.
    const Eigen::Vector2d corner = whole.vertices.col(0);
    Eigen::Index tight = 0;
    (fwp.h_rep->b() - fwp.h_rep->A() * (w0 + M * corner)).minCoeff(&tight);
    const internal::PlaneSection cut = internal::StructuredPlaneSection(
        internal::StanceSummands(stance, &ContactSets::feasible), w0, M, fwp.h_rep->A().row(tight).transpose());
    ASSERT_EQ(cut.status, ConversionStatus::kOk) << cut.message;
    EXPECT_EQ(cut.A.rows(), whole.vertices.cols());
    for (Eigen::Index e = 0; e < cut.A.rows(); ++e) {
      double nearest = INFINITY;
      for (Eigen::Index f = 0; f < fwp.h_rep->num_inequalities(); ++f) {
        nearest = std::min(nearest, (fwp.h_rep->A().row(f) - cut.A.row(e)).norm() +
                                        std::abs(fwp.h_rep->b()[f] - cut.b[e]) / fwp.h_rep->b().cwiseAbs().maxCoeff());
      }
      EXPECT_LT(nearest, 1e-9) << "facet " << e << " of the section is not a facet of the FWP";
    }
  }
}

TEST_F(FeasibleRegionTest, VerticesAreFeasibleAndAMillimetreOutIsNot) {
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

TEST_F(FeasibleRegionTest, SupportRegionContainsTheFeasibleRegion) {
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

TEST_F(FeasibleRegionTest, LargeTorqueLimitsGiveTheSupportRegion) {
  const Robot strong = MakeHyQ(Eigen::Vector3d(1e5, 1e5, 1e5));
  std::vector<FootContact> feet;
  const char* names[] = {"LF", "RF", "LH", "RH"};
  for (int i = 0; i < 4; ++i) feet.push_back({names[i], testing::HyQFeet()[i], std::nullopt});
  const Stance stance(Contacts(MakeRobotContacts(strong, feet, FrictionCone{}, kDefaultGravity)), Eigen::Vector3d::Zero(), *dd_);
  const Region feasible = RegionByProjection(stance, ContactLimits::kFrictionAndActuation, HyQQuery());
  const Region support = RegionByProjection(stance, ContactLimits::kFrictionOnly, HyQQuery());
  ASSERT_EQ(feasible.status, Region::Status::kOk);
  EXPECT_TRUE(SamePolygon(feasible, support, 1e-6));
}

TEST_F(FeasibleRegionTest, LargeFrictionConvergesInsideTheActuationRegion) {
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

TEST_F(FeasibleRegionTest, TooHeavyARobotHasAnEmptyRegion) {
  const Stance stance = testing::HyQStance(4, *dd_);
  RegionQuery heavy = HyQQuery();
  heavy.mass = 5000.0;
  EXPECT_EQ(RegionByProjection(stance, ContactLimits::kFrictionAndActuation, heavy).status, Region::Status::kEmpty);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd_);
  EXPECT_EQ(RegionByPreimage(*fwp.h_rep, stance.p_WO(), heavy, *dd_).status, Region::Status::kEmpty);
  EXPECT_EQ(RegionByPreimage(stance, ContactLimits::kFrictionAndActuation, heavy, *dd_).status,
            Region::Status::kEmpty);
  RegionQuery bad = HyQQuery();
  bad.mass = -1.0;
  EXPECT_THROW((void)RegionByProjection(stance, ContactLimits::kFrictionOnly, bad), std::invalid_argument);
  EXPECT_THROW((void)RegionByPreimage(stance, ContactLimits::kFrictionAndActuation, bad, *dd_), std::invalid_argument);
  bad = HyQQuery();
  bad.height = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)RegionByPreimage(stance, ContactLimits::kFrictionOnly, bad, *dd_), std::invalid_argument);
}

TEST_F(FeasibleRegionTest, TwoFeetGiveASegmentOrLess) {
  // On two feet the CoM must lie over the line between them: the region is a
  // segment (both routes).
  const Stance stance = testing::HyQStance(2, *dd_);
  const Region projection = RegionByProjection(stance, ContactLimits::kFrictionOnly, HyQQuery());
  const Region preimage = RegionByPreimage(*ComputeCWC(stance, *dd_).h_rep, stance.p_WO(), HyQQuery(), *dd_);
  ASSERT_EQ(projection.status, Region::Status::kOk) << projection.message;
  ASSERT_EQ(preimage.status, Region::Status::kOk) << preimage.message;
  EXPECT_EQ(projection.vertices.cols(), 2);
  const Region from_stance = RegionByPreimage(stance, ContactLimits::kFrictionAndActuation, HyQQuery(), *dd_);
  ASSERT_EQ(from_stance.status, Region::Status::kOk) << from_stance.message;
  EXPECT_TRUE(SamePolygon(from_stance, RegionByProjection(stance, ContactLimits::kFrictionAndActuation, HyQQuery()),
                          1e-6));
  EXPECT_TRUE(SamePolygon(preimage, projection, 1e-6));
  EXPECT_EQ(projection.area, 0.0);
}

// Random quadrupeds on 3 and 4 legs, and mirror-symmetric ones (whose FWPs
// have degenerate facets), each carrying a mass between 10 % and 90 % of
// what its legs can lift: the section's preimage and the projection give the
// same region, feasible and actuation — within 1 µm of each other's boundary
// (Hausdorff), the area to 1 µm times the perimeter, and the same vertices
// wherever each is resolved (SamePolygon). The vertex counts can differ
// where a chain of corners bulges less than a micron per corner (over 4000
// stances, one: MirroredQuadrupedStance(4, 3549), corners 25 µm apart and
// 0.2 µm off their neighbours' chord, on which the whole H-rep's preimage
// gives a third count). (Seed 193's actuation region once caught the
// projection re-inserting a vertex it had already found, 1.3e-9 off its
// edge, until it gave up with part of the polygon missing.)
TEST(FeasibleRegionPropertyTest, SectionPreimageAndProjectionAgreeOnRandomStances) {
  const auto dd = MakeBackend("dd");
  int walked = 0, nonempty = 0, same_vertices = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const int legs = 3 + static_cast<int>(seed % 2);
    const Stance stance = seed % 3 == 0 ? testing::MirroredQuadrupedStance(legs, seed, *dd)
                                        : testing::RandomQuadrupedStance(legs, seed, *dd);
    if (!stance.EmptyContacts().empty()) continue;
    double lift = 0.0;  // N: the most every leg can push up at once
    for (const ContactSets& contact : stance.contacts()) lift += contact.feasible.v_rep->vertices().row(2).maxCoeff();
    const double share = 0.1 + 0.8 * static_cast<double>((seed * 7919) % 101) / 100.0;
    const RegionQuery query{share * lift / 9.81, 0.0, kDefaultGravity};
    for (const ContactLimits limits : {ContactLimits::kFrictionAndActuation, ContactLimits::kActuationOnly}) {
      const Region section = RegionByPreimage(stance, limits, query, *dd);
      const Region projection = RegionByProjection(stance, limits, query);
      ASSERT_EQ(section.status, projection.status) << "seed " << seed << ": " << section.message;
      if (section.status != Region::Status::kOk) continue;
      ++nonempty;
      walked += section.message.empty();
      EXPECT_LE(std::max(FarthestVertex(section, projection), FarthestVertex(projection, section)), 1e-6)
          << "seed " << seed;
      EXPECT_NEAR(section.area, projection.area, 1e-6 * Perimeter(projection)) << "seed " << seed;
      same_vertices += static_cast<bool>(SamePolygon(section, projection, 1e-6));
    }
  }
  EXPECT_GT(nonempty, 300);
  EXPECT_EQ(same_vertices, nonempty);
  // Every section here is walked, corners through faces of codimension
  // three (common: a region's corner over a foot) included.
  EXPECT_EQ(walked, nonempty);
  std::cout << walked << " of " << nonempty << " regions by the section walk\n";
}

}  // namespace
}  // namespace actpoly
