#include "minkowski/facet_walk.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "summands.h"

namespace actpoly::internal::minkowski {
namespace {

// The facets of a walk as (normal, value) rows in the ambient space, the
// values about the ambient origin.
std::vector<std::pair<Eigen::VectorXd, double>> Rows(const FacetWalk& walk) {
  std::vector<std::pair<Eigen::VectorXd, double>> rows;
  for (int f = 0; f < walk.num_facets(); ++f) {
    const Eigen::VectorXd a = walk.AmbientNormal(f);
    rows.emplace_back(a, walk.value(f) + a.dot(walk.offset()));
  }
  return rows;
}

bool HasRow(const std::vector<std::pair<Eigen::VectorXd, double>>& rows, const Eigen::VectorXd& a, double b) {
  for (const auto& [normal, value] : rows) {
    if ((normal - a.normalized()).norm() < 1e-9 && std::abs(value - b / a.norm()) < 1e-9) return true;
  }
  return false;
}

TEST(FacetWalkTest, ATriangleAndASegmentMakeAPentagon) {
  WalkWorkspace workspace;
  FacetWalk walk(workspace, {testing::Triangle(), testing::Segment(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1))});
  ASSERT_TRUE(walk.Walk()) << walk.message();
  EXPECT_EQ(walk.dimension(), 2);
  const auto rows = Rows(walk);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_TRUE(HasRow(rows, Eigen::Vector2d(0, -1), 0));      // the triangle's legs
  EXPECT_TRUE(HasRow(rows, Eigen::Vector2d(-1, 0), 0));
  EXPECT_TRUE(HasRow(rows, Eigen::Vector2d(1, 1), 3));       // its hypotenuse moved by (1, 1)
  EXPECT_TRUE(HasRow(rows, Eigen::Vector2d(1, -1), 1));      // the segment's sides
  EXPECT_TRUE(HasRow(rows, Eigen::Vector2d(-1, 1), 1));
  std::vector<VertexKey> vertices;
  ASSERT_TRUE(walk.AllVertexKeys(vertices));
  EXPECT_EQ(vertices.size(), 5u);
}

// Two regular pentagons, one turned by 36°: a decagon; a pentagon and its
// own copy: a pentagon twice as large, every edge a degenerate facet (two
// parallel summand edges) whose vertices come from a walk one dimension down.
TEST(FacetWalkTest, APentagonPairIsADecagonOrAPentagon) {
  const auto pentagon = [](double turn) {
    PointSummand p;
    p.points.resize(2, 5);
    for (int j = 0; j < 5; ++j) {
      const double angle = turn + 2.0 * std::numbers::pi * j / 5.0;
      p.points.col(j) = Eigen::Vector2d(std::cos(angle), std::sin(angle));
      p.facets.push_back((Mask{1} << j) | (Mask{1} << ((j + 1) % 5)));
    }
    return p;
  };
  WalkWorkspace workspace;
  FacetWalk turned(workspace, {pentagon(0.0), pentagon(std::numbers::pi / 5.0)});
  ASSERT_TRUE(turned.Walk()) << turned.message();
  EXPECT_EQ(turned.num_facets(), 10);
  FacetWalk twice(workspace, {pentagon(0.0), pentagon(0.0)});
  ASSERT_TRUE(twice.Walk()) << twice.message();
  ASSERT_EQ(twice.num_facets(), 5);
  const double apothem = std::cos(std::numbers::pi / 5.0);
  for (const auto& [normal, value] : Rows(twice)) EXPECT_NEAR(value, 2.0 * apothem, 1e-12);
  std::vector<VertexKey> vertices;
  ASSERT_TRUE(twice.AllVertexKeys(vertices)) << twice.message();
  ASSERT_EQ(vertices.size(), 5u);
  for (const VertexKey& key : vertices) EXPECT_EQ(key[0], key[1]);  // each vertex is a vertex taken twice
}

// Two unit boxes in R³ (a cube of side 2) and a flat square in R³ (a
// lower-dimensional sum, with the plane's normal as its complement).
TEST(FacetWalkTest, BoxesSumToABoxAndAFlatSumStaysFlat) {
  WalkWorkspace workspace;
  FacetWalk boxes(workspace, {testing::Cube(1.0), testing::Cube(1.0)});
  ASSERT_TRUE(boxes.Walk()) << boxes.message();
  const auto rows = Rows(boxes);
  ASSERT_EQ(rows.size(), 6u);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_TRUE(HasRow(rows, Eigen::Vector3d::Unit(axis), 2.0));
    EXPECT_TRUE(HasRow(rows, -Eigen::Vector3d::Unit(axis), 0.0));
  }
  std::vector<VertexKey> vertices;
  ASSERT_TRUE(boxes.AllVertexKeys(vertices));
  EXPECT_EQ(vertices.size(), 8u);
  FacetWalk flat(workspace, {testing::Segment(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1)),
                             testing::Segment(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 1, 0))});
  ASSERT_TRUE(flat.Walk()) << flat.message();
  EXPECT_EQ(flat.dimension(), 2);
  EXPECT_EQ(flat.num_facets(), 4);
  ASSERT_EQ(flat.complement().cols(), 1);
  EXPECT_NEAR(std::abs(flat.complement()(2, 0)), 1.0, 1e-12);
}

}  // namespace
}  // namespace actpoly::internal::minkowski
