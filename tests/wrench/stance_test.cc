#include "actpoly/wrench/stance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <stdexcept>
#include <string>

#include "actpoly/backends/backend.h"
#include "actpoly/wrench/actuation_polytope.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

TEST(StanceTest, WrenchMapGivesForceAndMomentAboutTheReferencePoint) {
  const Eigen::Vector3d p(0.3, 0.2, -0.5), o(0.1, 0.0, 0.2), f(10, -20, 300);
  const Eigen::Matrix<double, 6, 1> w = WrenchMap(p, o) * f;
  EXPECT_TRUE(w.head<3>().isApprox(f));
  EXPECT_TRUE(w.tail<3>().isApprox((p - o).cross(f)));
}

// A box of forces [−100, 100]² × [lo, hi] N.
HPolytope BoxSet(double lo, double hi) {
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
  const Stance stance({{"A", Eigen::Vector3d(0.3, 0.2, 0), BoxSet(-50, 400), FrictionCone{}},
                       {"B", Eigen::Vector3d(-0.3, 0.2, 0), BoxSet(-50, 400), FrictionCone{}}},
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
  const Stance stance({{"up", Eigen::Vector3d::Zero(), BoxSet(-50, 400), FrictionCone{}},
                       {"down", Eigen::Vector3d::UnitX(), BoxSet(-400, -50), FrictionCone{}}},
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
  EXPECT_NE(message({{"LF", Eigen::Vector3d::Zero(), BoxSet(0, 1), slippery}}, Eigen::Vector3d::Zero()).find("'LF'"),
            std::string::npos);
  EXPECT_NE(message({{"LF", Eigen::Vector3d::Zero(), HPolytope::MakeEmpty(2), FrictionCone{}}}, Eigen::Vector3d::Zero())
                .find("R^3"),
            std::string::npos);
  EXPECT_NE(message({{"LF", Eigen::Vector3d(NAN, 0, 0), BoxSet(0, 1), FrictionCone{}}}, Eigen::Vector3d::Zero()),
            "accepted");
}

// P's box from its rows alone: for random legs it holds every vertex the
// conversion finds, and is their box to the padding; any other H-rep (rows
// missing or not in opposite pairs, a singular leg) gives none.
TEST(StanceTest, AParallelepipedsBoxComesFromItsRows) {
  const auto dd = MakeBackend("dd");
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Contact c = testing::RandomContact(trial % 4, rng);
    const std::optional<ForceBox> box = ParallelepipedBox(c.actuation);
    ASSERT_TRUE(box) << trial;
    const Conversion P = dd->ToVRepresentation(c.actuation);
    ASSERT_EQ(P.status, ConversionStatus::kOk);
    const Eigen::MatrixXd& V = P.v_rep->vertices();
    const double scale = std::max(1.0, V.cwiseAbs().maxCoeff());
    EXPECT_TRUE((V.colwise() - box->lower).minCoeff() >= 0.0) << trial;
    EXPECT_TRUE((box->upper.replicate(1, V.cols()) - V).minCoeff() >= 0.0) << trial;
    EXPECT_LE((V.rowwise().minCoeff() - box->lower).cwiseAbs().maxCoeff(), 1e-8 * scale) << trial;
    EXPECT_LE((V.rowwise().maxCoeff() - box->upper).cwiseAbs().maxCoeff(), 1e-8 * scale) << trial;
  }
  const Eigen::Matrix3d J = Eigen::Vector3d(0.3, 0.2, 0.4).asDiagonal();
  const Eigen::Vector3d g = Eigen::Vector3d::Zero(), limit(40, 80, 80);
  const HPolytope P = ActuationHRepresentation(J, g, -limit, limit);
  ASSERT_TRUE(ParallelepipedBox(P));
  EXPECT_TRUE(ParallelepipedBox(P)->upper.isApprox(Eigen::Vector3d(40 / 0.3, 80 / 0.2, 80 / 0.4), 1e-8));
  EXPECT_FALSE(ParallelepipedBox(HPolytope(P.A().topRows(5), P.b().head(5))));  // a row missing
  Eigen::MatrixXd tilted = P.A();
  tilted.row(3) = Eigen::RowVector3d(0.6, 0.8, 0.0);
  EXPECT_FALSE(ParallelepipedBox(HPolytope(tilted, P.b())));  // a row without its opposite
  Eigen::Matrix3d singular = J;
  singular.col(2) = singular.col(1) + Eigen::Vector3d(0, 0, 1e-12);
  EXPECT_FALSE(ParallelepipedBox(ActuationHRepresentation(singular, g, -limit, limit)));  // ‖N‖‖N⁻¹‖ > 1e8
  EXPECT_FALSE(ParallelepipedBox(HPolytope::MakeBox(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2))));
}

}  // namespace
}  // namespace actpoly
