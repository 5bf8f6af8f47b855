// Cases that the property tests found and rapidcheck shrank, kept by name.

#include <gtest/gtest.h>

#include "actpoly/backends/backend.h"
#include "compare.h"
#include "random_inputs.h"

namespace actpoly {
namespace {

// CrossBackend/RandomPointCloudsRoundTrip, d = 4, n = 6, seed 0: the H-rep
// of six Gaussian points, back to vertices by CGAL through polarity. The
// rounded dual points make one dual facet slightly folded to CGAL's exact
// predicates, and its triangulation held a flat sliver whose "plane" had
// β = 0: the backend called the bounded set unbounded.
TEST(BackendRegressionTest, CgalSkipsTheFlatSliversOfAFoldedFacet) {
  if (!testing::Registered("cgal")) GTEST_SKIP() << "built without CGAL";
  const VPolytope cloud(testing::GaussianPoints(4, 6, 0));
  const Conversion h = ToHRepresentation(cloud, *MakeBackend("dd"));
  ASSERT_EQ(h.status, ConversionStatus::kOk);
  for (const char* name : {"cgal", "cgal_exact"}) {
    const Conversion v = ToVRepresentation(*h.h_rep, *MakeBackend(name));
    ASSERT_EQ(v.status, ConversionStatus::kOk) << name << ": " << v.diagnostics.message;
    EXPECT_TRUE(testing::SameColumnSet(v.v_rep->vertices(), h.v_rep->vertices(), 1e-9)) << name;
  }
}

// ExactBackendsAgreeOnIntegerHRepresentations: inequalities whose implicit
// equalities pin the set to one point. A backend that needs an interior
// point re-enters with them as equalities, leaving a 0-dimensional core,
// and the coordinate choice ran a QR on an empty matrix (a crash).
TEST(BackendRegressionTest, ImplicitEqualitiesDownToAPointNeedNoInteriorPoint) {
  Eigen::MatrixXd A(4, 2);
  A << 1, 0, -1, 0, 0, 1, 1, -1;
  const HPolytope point(A, Eigen::Vector4d(0, 0, 0, 0));  // x = 0, then y ≤ 0 and x − y ≤ 0: y = 0
  for (const std::string& name : KnownBackends()) {
    const Conversion v = ToVRepresentation(point, *MakeBackend(name));
    ASSERT_EQ(v.status, ConversionStatus::kOk) << name << ": " << v.diagnostics.message;
    EXPECT_EQ(v.dimension(), 0) << name;
    EXPECT_TRUE(testing::SameColumnSet(v.v_rep->vertices(), Eigen::Vector2d::Zero(), 1e-12)) << name;
  }
}

}  // namespace
}  // namespace actpoly
