#include "actpoly/wrench/friction_cone.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

namespace actpoly {
namespace {

TEST(FrictionConeTest, OuterPyramidIsJetLegsConvention) {
  FrictionCone cone;
  cone.mu = 0.5;
  cone.approximation = ConeApproximation::kOuter;
  const HPolytope C = cone.ToHPolytope();
  EXPECT_TRUE(C.Contains(Eigen::Vector3d(0.5, 0.5, 1.0), 1e-12));  // |f_x| ≤ μ f_z and |f_y| ≤ μ f_z
  EXPECT_FALSE(C.Contains(Eigen::Vector3d(0.51, 0.0, 1.0), 1e-12));
}

TEST(FrictionConeTest, InnerPyramidHasItsEdgesOnTheCone) {
  FrictionCone cone;
  cone.mu = 0.8;
  cone.edges = 4;
  const HPolytope C = cone.ToHPolytope();
  const double inner = 0.8 / std::sqrt(2.0);
  EXPECT_TRUE(C.Contains(Eigen::Vector3d(inner, 0.0, 1.0), 1e-12));
  EXPECT_FALSE(C.Contains(Eigen::Vector3d(inner + 1e-6, 0.0, 1.0), 1e-12));
  const Eigen::Matrix3Xd edges = cone.EdgeRays();
  for (Eigen::Index j = 0; j < edges.cols(); ++j) {
    const Eigen::Vector3d e = edges.col(j);
    EXPECT_NEAR(e.head<2>().norm() / e.z(), 0.8, 1e-12);  // on the circular cone
    EXPECT_TRUE(C.Contains(e, 1e-12));
    EXPECT_NEAR((C.A() * e - C.b()).maxCoeff(), 0.0, 1e-12);  // on the pyramid's boundary
  }
}

TEST(FrictionConeTest, TangentBasisFollowsTheStatedRule) {
  FrictionCone cone;
  cone.normal = Eigen::Vector3d(0.0, 0.0, 2.0);
  Eigen::Matrix3d frame = cone.Frame();
  EXPECT_TRUE(frame.col(1).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(frame.col(2).isApprox(Eigen::Vector3d::UnitY()));
  cone.normal = Eigen::Vector3d::UnitX();
  frame = cone.Frame();
  EXPECT_TRUE(frame.col(1).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(frame.col(2).isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(FrictionConeTest, TiltedConeContainsItsNormalAndExcludesTheTangent) {
  FrictionCone cone;
  cone.normal = Eigen::Vector3d(0.3, -0.2, 1.0);
  cone.edges = 7;
  const HPolytope C = cone.ToHPolytope();
  const Eigen::Vector3d n = cone.normal.normalized();
  EXPECT_TRUE(C.Contains(n, 0.0));
  EXPECT_FALSE(C.Contains(cone.Frame().col(1), 1e-9));
  EXPECT_EQ(C.num_inequalities(), 7);
}

TEST(FrictionConeTest, NormalForceBoundsAddRows) {
  FrictionCone cone;
  cone.f_min = 10.0;
  cone.f_max = 500.0;
  const HPolytope C = cone.ToHPolytope();
  EXPECT_EQ(C.num_inequalities(), 6);
  EXPECT_FALSE(C.Contains(Eigen::Vector3d(0, 0, 5), 1e-9));
  EXPECT_FALSE(C.Contains(Eigen::Vector3d(0, 0, 501), 1e-9));
  EXPECT_TRUE(C.Contains(Eigen::Vector3d(0, 0, 100), 1e-9));
}

// A normal whose norm overflows a double is still a direction: the cone
// stays the one about (1, 0, 1)/√2, rejecting forces against it.
TEST(FrictionConeTest, HugeNormalIsNormalisedWithoutOverflow) {
  FrictionCone cone;
  cone.normal = Eigen::Vector3d(1e200, 0.0, 1e200);
  const Eigen::Vector3d n = cone.Frame().col(0);
  EXPECT_LT((n - Eigen::Vector3d(1.0, 0.0, 1.0).normalized()).norm(), 1e-15);
  const HPolytope C = cone.ToHPolytope();
  EXPECT_TRUE(C.Contains(10.0 * n, 1e-9));
  EXPECT_FALSE(C.Contains(-10.0 * n, 1e-9));
  EXPECT_FALSE(C.Contains(Eigen::Vector3d(0.0, 0.0, -10.0), 1e-9));
}

TEST(FrictionConeTest, InvalidConesNameTheField) {
  auto message = [](FrictionCone cone) -> std::string {
    try {
      cone.Validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  FrictionCone cone;
  cone.mu = 0.0;
  EXPECT_NE(message(cone).find("mu = 0"), std::string::npos);
  cone.mu = -1.0;
  EXPECT_NE(message(cone).find("mu = -1"), std::string::npos);
  cone = FrictionCone{};
  cone.normal.setZero();
  EXPECT_NE(message(cone).find("normal"), std::string::npos);
  cone = FrictionCone{};
  cone.normal.x() = std::nan("");
  EXPECT_NE(message(cone).find("normal"), std::string::npos);
  cone = FrictionCone{};
  cone.edges = 2;
  EXPECT_NE(message(cone).find("edges = 2"), std::string::npos);
  cone.edges = FrictionCone::kMaxEdges + 1;
  EXPECT_NE(message(cone).find("edges = 17 must be in [3, 16]"), std::string::npos) << message(cone);
  cone = FrictionCone{};
  cone.mu = 1e300;
  EXPECT_NE(message(cone).find("mu = 1e+300"), std::string::npos) << message(cone);
  cone = FrictionCone{};
  cone.f_min = 10;
  cone.f_max = 5;
  EXPECT_NE(message(cone).find("f_max"), std::string::npos);
  EXPECT_THROW(ParseConeApproximation("middle"), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
