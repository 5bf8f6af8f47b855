#include "actpoly/backends/internal/canonical_form.h"

#include <gtest/gtest.h>

#include <cmath>

namespace actpoly::internal {
namespace {

// The unit square with redundant rows and non-extreme points.
TEST(CanonicalFormTest, KeepsTheFacetsAndVerticesOfTheUnitSquare) {
  Eigen::MatrixXd A(6, 2);
  A << 1, 0, 0, 1, -1, 0, 0, -1, 1 / std::sqrt(2.0), 1 / std::sqrt(2.0), 1, 0;
  Eigen::VectorXd b(6);
  b << 1, 1, 0, 0, 3 / std::sqrt(2.0), 1;  // x + y ≤ 3 touches nothing; the last row repeats the first
  Eigen::MatrixXd points(2, 6);
  points << 0, 1, 0, 1, 0.5, 1,  //
      0, 0, 1, 1, 0.5, 0.5;      // four corners, the centre, a point mid-edge
  const CanonicalForm form = Canonicalise(A, b, points, Eigen::MatrixXd(2, 0), 1e-9);
  EXPECT_EQ(form.facet_rows, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(form.vertex_columns, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(form.ray_columns.empty());
  ASSERT_EQ(form.incidence.num_facets(), 4);
  EXPECT_EQ(form.incidence.facet_vertices[0], (std::vector<int>{1, 3}));  // x = 1: (1, 0) and (1, 1)
  EXPECT_EQ(form.incidence.facet_vertices[3], (std::vector<int>{0, 1}));  // y = 0: (0, 0) and (1, 0)
  EXPECT_EQ(form.max_violation, 0.0);
}

TEST(CanonicalFormTest, KeepsTheExtremeRaysOfACone) {
  Eigen::MatrixXd A(2, 2);
  A << -1, 0, 0, -1;
  Eigen::MatrixXd rays(2, 3);
  rays << 1, 0, 1 / std::sqrt(2.0),  //
      0, 1, 1 / std::sqrt(2.0);      // the diagonal is not extreme
  const CanonicalForm form = Canonicalise(A, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), rays, 1e-9);
  EXPECT_EQ(form.facet_rows, (std::vector<int>{0, 1}));
  EXPECT_EQ(form.vertex_columns, (std::vector<int>{0}));
  EXPECT_EQ(form.ray_columns, (std::vector<int>{0, 1}));
  EXPECT_EQ(form.incidence.facet_rays[0], (std::vector<int>{1}));  // x = 0 holds the ray (0, 1)
}

TEST(CanonicalFormTest, ReportsHowFarAGeneratorIsOutside) {
  Eigen::MatrixXd A(2, 1);
  A << 1, -1;
  Eigen::MatrixXd points(1, 2);
  points << 0, 1.5;  // the second is 0.5 beyond x ≤ 1
  const CanonicalForm form = Canonicalise(A, Eigen::Vector2d(1, 0), points, Eigen::MatrixXd(1, 0), 1e-9);
  EXPECT_NEAR(form.max_violation, 0.5, 1e-12);
}

}  // namespace
}  // namespace actpoly::internal
