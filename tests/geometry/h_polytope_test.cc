#include "actpoly/geometry/h_polytope.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace actpoly {
namespace {

TEST(HPolytopeTest, NormalisesRowsToUnitLength) {
  Eigen::MatrixXd A(2, 2);
  A << 3, 4, 0, -2;
  const HPolytope P(A, Eigen::Vector2d(10, 4));
  EXPECT_NEAR(P.A().row(0).norm(), 1.0, 1e-15);
  EXPECT_NEAR(P.b()(0), 2.0, 1e-15);
  EXPECT_NEAR(P.b()(1), 2.0, 1e-15);
}

TEST(HPolytopeTest, ContainsRespectsTolerance) {
  const HPolytope box = HPolytope::MakeBox(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(1, 0), 0.0));
  EXPECT_FALSE(box.Contains(Eigen::Vector2d(1.001, 0), 1e-4));
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(1.001, 0), 1e-2));
}

TEST(HPolytopeTest, ContainsChecksEqualities) {
  const HPolytope segment(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(1, 1), Eigen::RowVector2d(0, 1),
                          Eigen::VectorXd::Zero(1));
  EXPECT_TRUE(segment.Contains(Eigen::Vector2d(0.5, 0), 1e-12));
  EXPECT_FALSE(segment.Contains(Eigen::Vector2d(0.5, 0.1), 1e-12));
}

TEST(HPolytopeTest, SupportOfABoxIsItsCorner) {
  const HPolytope box = HPolytope::MakeBox(Eigen::Vector3d(-1, -2, -3), Eigen::Vector3d(1, 2, 3));
  const SupportResult s = box.Support(Eigen::Vector3d(1, -1, 1));
  ASSERT_EQ(s.status, SupportStatus::kFinite);
  EXPECT_NEAR(s.value, 1 + 2 + 3, 1e-12);
  EXPECT_TRUE(s.point.isApprox(Eigen::Vector3d(1, -2, 3), 1e-12));
}

TEST(HPolytopeTest, SupportDetectsUnboundedAndEmpty) {
  const HPolytope half_plane(Eigen::RowVector2d(0, 1), Eigen::VectorXd::Zero(1));
  EXPECT_EQ(half_plane.Support(Eigen::Vector2d(1, 0)).status, SupportStatus::kUnbounded);
  EXPECT_EQ(half_plane.Support(Eigen::Vector2d(0, 1)).status, SupportStatus::kFinite);
  EXPECT_EQ(HPolytope::MakeEmpty(3).Support(Eigen::Vector3d(1, 0, 0)).status, SupportStatus::kEmpty);
}

TEST(HPolytopeTest, EmptinessAndBoundedness) {
  const HPolytope box = HPolytope::MakeBox(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  EXPECT_FALSE(box.IsEmpty());
  EXPECT_TRUE(box.IsBounded());
  const HPolytope strip(Eigen::RowVector2d(0, 1), Eigen::VectorXd::Ones(1));
  EXPECT_FALSE(strip.IsBounded());
  EXPECT_TRUE(HPolytope::MakeEmpty(2).IsEmpty());
  EXPECT_TRUE(HPolytope::MakeEmpty(2).IsBounded());
  // A cone with apex 0 is unbounded.
  Eigen::MatrixXd A(2, 2);
  A << 1, -1, -1, -1;
  EXPECT_FALSE(HPolytope(A, Eigen::Vector2d::Zero()).IsBounded());
}

TEST(HPolytopeTest, RejectsNonFiniteEntriesNamingThem) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  A(1, 0) = std::numeric_limits<double>::quiet_NaN();
  try {
    const HPolytope P(A, Eigen::Vector2d(1, 1));
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("A(1, 0)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(HPolytope(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(1, std::numeric_limits<double>::infinity())),
               std::invalid_argument);
}

TEST(HPolytopeTest, RejectsMismatchedSizesZeroRowsAndZeroDimension) {
  EXPECT_THROW(HPolytope(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector3d(1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(HPolytope(Eigen::MatrixXd::Zero(1, 2), Eigen::VectorXd::Ones(1)), std::invalid_argument);
  EXPECT_THROW(HPolytope(Eigen::MatrixXd(0, 0), Eigen::VectorXd(0)), std::invalid_argument);
  EXPECT_THROW(HPolytope(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(1, 1), Eigen::MatrixXd::Identity(1, 3),
                         Eigen::VectorXd::Zero(1)),
               std::invalid_argument);
  EXPECT_THROW(HPolytope::MakeBox(Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)), std::invalid_argument);
}

TEST(HPolytopeTest, NoRowsIsTheWholeSpace) {
  const HPolytope all(Eigen::MatrixXd(0, 3), Eigen::VectorXd(0));
  EXPECT_TRUE(all.Contains(Eigen::Vector3d(1e6, -1e6, 3), 0.0));
  EXPECT_FALSE(all.IsBounded());
  EXPECT_FALSE(all.IsEmpty());
}

TEST(HPolytopeTest, QueriesCheckTheirArguments) {
  const HPolytope box = HPolytope::MakeBox(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  EXPECT_THROW((void)box.Contains(Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW((void)box.Contains(Eigen::Vector2d::Zero(), -1.0), std::invalid_argument);
  EXPECT_THROW((void)box.Support(Eigen::Vector2d(std::nan(""), 0)), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
