#include "minkowski/summand_faces.h"

#include <gtest/gtest.h>

#include "summands.h"

namespace actpoly::internal::minkowski {
namespace {

// Vertex sets of the unit cube (vertex j at the bits of j).
constexpr Mask kBottom = 0b00001111, kFront = 0b00110011, kCorner0 = 0b1;

SummandFaces UnitCube() {
  const PointSummand cube = testing::Cube(1.0);
  SummandFaces faces;
  faces.Reset(cube.points, cube.facets, 3, nullptr);
  return faces;
}

TEST(SummandFacesTest, FacesHaveTheirDimensionAndFacets) {
  SummandFaces cube = UnitCube();
  EXPECT_EQ(cube.Face(0xff).dim, 3);
  EXPECT_EQ(cube.Face(kBottom).dim, 2);
  EXPECT_EQ(cube.Face(kBottom & kFront).dim, 1);
  EXPECT_EQ(cube.Face(kCorner0).dim, 0);
  SummandFace& bottom = cube.Face(kBottom);
  std::vector<Mask> edges = cube.FaceFacets(bottom);
  std::sort(edges.begin(), edges.end());
  EXPECT_EQ(edges, (std::vector<Mask>{0b0011, 0b0101, 0b1010, 0b1100}));
  EXPECT_EQ(cube.FaceFacets(cube.Face(0xff)).size(), 6u);
}

TEST(SummandFacesTest, SupportClosureAndNeighbours) {
  SummandFaces cube = UnitCube();
  double value = 0.0;
  // The points as given (the walk centres them): the top corner is (1, 1, 1).
  EXPECT_EQ(cube.Support(Vec6(1, 1, 1, 0, 0, 0), &value), Mask{0b10000000});
  EXPECT_NEAR(value, 3.0, 1e-12);
  EXPECT_EQ(cube.Support(Vec6(0, 0, -1, 0, 0, 0), &value), kBottom);
  EXPECT_EQ(cube.Closure(0b1001), kBottom);  // two opposite corners of the bottom
  EXPECT_EQ(cube.Closure(0b10000001), Mask{0xff});
  EXPECT_EQ(cube.Neighbours(kCorner0), Mask{0b00010110});  // the corners one edge away
  EXPECT_EQ(cube.global(), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(SummandFacesTest, ASetOfSummandsSupportsAndSpansTogether) {
  SummandSet set =
      testing::Set({testing::Triangle(), testing::Segment(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1))}, 2);
  double value = 0.0;
  const FaceKey S = set.Support(Vec6(1, 1, 0, 0, 0, 0), &value);  // the hypotenuse plus the segment's top
  EXPECT_EQ(S.masks[0], Mask{0b110});
  EXPECT_EQ(S.masks[1], Mask{0b10});
  EXPECT_EQ(set.FaceDimensionSum(S), 1);
  EXPECT_EQ(set.MemberKeys(S).size(), 2u);
  SpanCounter span(2, 1e-9);
  set.AddDirections(S, span);
  EXPECT_EQ(span.rank(), 1);
  const Columns6 D = set.Directions(set.Faces(S));
  ASSERT_EQ(D.cols(), 1);
  EXPECT_NEAR(D.col(0).head<2>().dot(Eigen::Vector2d(1, 1)), 0.0, 1e-12);  // along the hypotenuse
}

}  // namespace
}  // namespace actpoly::internal::minkowski
