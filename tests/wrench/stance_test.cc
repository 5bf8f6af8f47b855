#include "actpoly/wrench/stance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "actpoly/wrench/actuation_polytope.h"

namespace actpoly {
namespace {

TEST(StanceTest, WrenchMapGivesForceAndMomentAboutTheReferencePoint) {
  const Eigen::Vector3d p(0.3, 0.2, -0.5), o(0.1, 0.0, 0.2), f(10, -20, 300);
  const Eigen::Matrix<double, 6, 1> w = WrenchMap(p, o) * f;
  EXPECT_TRUE(w.head<3>().isApprox(f));
  EXPECT_TRUE(w.tail<3>().isApprox((p - o).cross(f)));
}

// A box of forces [−100, 100]² × [lo, hi] N.
HPolytope ForceBox(double lo, double hi) {
  Eigen::MatrixXd A(6, 3);
  A << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
  Eigen::VectorXd b(6);
  b << 100, 100, hi, 100, 100, -lo;
  return HPolytope(A, b);
}

const ConversionBackend& Dd() {
  static const auto dd = MakeBackend("dd");
  return *dd;
}

TEST(StanceTest, FeasibleForcesAreTheActuationBoxWithinTheCone) {
  const Stance stance({{"A", Eigen::Vector3d(0.3, 0.2, 0), ForceBox(-50, 400), FrictionCone{}},
                       {"B", Eigen::Vector3d(-0.3, 0.2, 0), ForceBox(-50, 400), FrictionCone{}}},
                      Eigen::Vector3d(0, 0, 0.5), Dd());
  ASSERT_EQ(stance.num_contacts(), 2);
  EXPECT_TRUE(stance.G(1).isApprox(WrenchMap(Eigen::Vector3d(-0.3, 0.2, 0), Eigen::Vector3d(0, 0, 0.5))));
  for (const ContactSets& c : stance.contacts()) {
    ASSERT_TRUE(c.feasible.succeeded()) << c.name;
    const Eigen::MatrixXd& V = c.feasible.v_rep->vertices();
    for (Eigen::Index j = 0; j < V.cols(); ++j) {
      EXPECT_TRUE(c.actuation.h_rep->Contains(V.col(j), 1e-9)) << c.name;
      EXPECT_TRUE(c.cone.Contains(V.col(j), 1e-9)) << c.name;
    }
    // The pyramid's apex is the origin; its cap is the box's top at 400 N.
    EXPECT_NEAR(V.row(2).maxCoeff(), 400.0, 1e-9);
    EXPECT_NEAR(V.row(2).minCoeff(), 0.0, 1e-9);
    EXPECT_EQ(c.cone_edges.cols(), 4);
  }
  EXPECT_TRUE(stance.EmptyContacts().empty());
}

TEST(StanceTest, AContactThatCannotPushIsNamed) {
  // Only downward forces: nothing in the friction cone.
  const Stance stance({{"up", Eigen::Vector3d::Zero(), ForceBox(-50, 400), FrictionCone{}},
                       {"down", Eigen::Vector3d::UnitX(), ForceBox(-400, -50), FrictionCone{}}},
                      Eigen::Vector3d::Zero(), Dd());
  EXPECT_EQ(stance.EmptyContacts(), (std::vector<std::string>{"down"}));
}

TEST(StanceTest, BadContactsAreRefusedByName) {
  const auto message = [](const std::vector<Contact>& contacts, const Eigen::Vector3d& p_WO) {
    try {
      (void)Stance(contacts, p_WO, Dd());
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({}, Eigen::Vector3d::Zero()).find("at least one contact"), std::string::npos);
  FrictionCone slippery;
  slippery.mu = -1.0;
  EXPECT_NE(message({{"LF", Eigen::Vector3d::Zero(), ForceBox(0, 1), slippery}}, Eigen::Vector3d::Zero()).find("'LF'"),
            std::string::npos);
  EXPECT_NE(message({{"LF", Eigen::Vector3d::Zero(), HPolytope::MakeEmpty(2), FrictionCone{}}}, Eigen::Vector3d::Zero())
                .find("R^3"),
            std::string::npos);
  EXPECT_NE(message({{"LF", Eigen::Vector3d(NAN, 0, 0), ForceBox(0, 1), FrictionCone{}}}, Eigen::Vector3d::Zero()),
            "accepted");
}

}  // namespace
}  // namespace actpoly
