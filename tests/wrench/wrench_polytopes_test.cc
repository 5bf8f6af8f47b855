#include "actpoly/wrench/wrench_polytopes.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "actpoly/wrench/robot_stance.h"
#include "cases.h"
#include "checks.h"
#include "compare.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

using testing::IsCorrectHRepresentation;
using testing::SameFacets;
using testing::VertexSums;

// Every sum of one vertex per contact: the generic route's input.

Contact BoxContact(const std::string& name, const Eigen::Vector3d& p, const Eigen::Vector3d& lower,
                   const Eigen::Vector3d& upper, double mu) {
  Contact c{name, p, HPolytope::MakeBox(lower, upper), FrictionCone{}};
  c.friction.mu = mu;
  return c;
}

class WrenchPolytopesTest : public ::testing::Test {
 protected:
  std::unique_ptr<ConversionBackend> dd_ = MakeBackend("dd");
};

TEST_F(WrenchPolytopesTest, OneContactFwpIsTheMappedForceSet) {
  const Stance stance = testing::HyQStance(1, *dd_);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd_, true);
  ASSERT_EQ(fwp.status, ConversionStatus::kOk) << fwp.diagnostics.message;
  EXPECT_EQ(fwp.dimension(), 3);
  EXPECT_EQ(fwp.h_rep->num_equalities(), 3);
  EXPECT_EQ(fwp.h_rep->num_inequalities(), stance.contacts()[0].feasible.incidence.num_facets());
  EXPECT_TRUE(IsCorrectHRepresentation(VertexSums(stance, &ContactSets::feasible), fwp, 1));
}

TEST_F(WrenchPolytopesTest, TwoContactsGiveAFiveDimensionalSum) {
  const Stance stance = testing::HyQStance(2, *dd_);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd_, true);
  ASSERT_EQ(fwp.status, ConversionStatus::kOk) << fwp.diagnostics.message;
  EXPECT_EQ(fwp.dimension(), 5);
  // The squeezing direction: a force along p₁ − p₂ applied at both feet in
  // opposite senses is invisible, so the equality's normal is G-orthogonal to it.
  const Eigen::Vector3d d = stance.contacts()[0].p_WC - stance.contacts()[1].p_WC;
  const Eigen::Matrix<double, 6, 1> squeeze = stance.G(0) * d - stance.G(1) * d;
  EXPECT_LT((fwp.h_rep->A() * squeeze).cwiseAbs().maxCoeff(), 1e-9);
  const Conversion generic = ComputeFWP(stance, SumMethod::kGeneric, *dd_);
  ASSERT_EQ(generic.status, ConversionStatus::kOk);
  EXPECT_TRUE(SameFacets(*fwp.h_rep, *generic.h_rep, 1e-6));
  EXPECT_TRUE(IsCorrectHRepresentation(VertexSums(stance, &ContactSets::feasible), fwp, 2));
}

TEST_F(WrenchPolytopesTest, ThreeContactsMatchTheGenericRouteByEveryCheck) {
  const Stance stance = testing::HyQStance(3, *dd_);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd_, true);
  ASSERT_EQ(fwp.status, ConversionStatus::kOk) << fwp.diagnostics.message;
  EXPECT_EQ(fwp.dimension(), 6);
  const Conversion generic = ComputeFWP(stance, SumMethod::kGeneric, *dd_);
  ASSERT_EQ(generic.status, ConversionStatus::kOk);
  EXPECT_EQ(fwp.h_rep->num_inequalities(), generic.h_rep->num_inequalities());
  EXPECT_EQ(fwp.v_rep->num_vertices(), generic.v_rep->num_vertices());
  EXPECT_TRUE(SameFacets(*fwp.h_rep, *generic.h_rep, 1e-6));
  EXPECT_TRUE(IsCorrectHRepresentation(VertexSums(stance, &ContactSets::feasible), fwp, 3));
}

TEST_F(WrenchPolytopesTest, HyQFourLegFwpMatchesGenericQhull) {
  const auto qhull = MakeBackend("qhull");
  const Stance stance = testing::HyQStance(4, *dd_);
  const Conversion structured = ComputeFWP(stance, SumMethod::kStructured, *dd_, true);
  ASSERT_EQ(structured.status, ConversionStatus::kOk) << structured.diagnostics.message;
  const Conversion generic = ComputeFWP(stance, SumMethod::kGeneric, *qhull);
  ASSERT_EQ(generic.status, ConversionStatus::kOk) << generic.diagnostics.message;
  EXPECT_EQ(structured.h_rep->num_inequalities(), generic.h_rep->num_inequalities());
  EXPECT_EQ(structured.v_rep->num_vertices(), generic.v_rep->num_vertices());
  EXPECT_TRUE(SameFacets(*structured.h_rep, *generic.h_rep, 1e-6));
}

// The rectangular stance: a third of its facets have dependent summand
// faces, most of which split into classes of independent directions.
TEST_F(WrenchPolytopesTest, SymmetricHyQFwpMatchesGenericQhull) {
  const auto qhull = MakeBackend("qhull");
  const Stance stance = testing::HyQSymmetricStance(*dd_);
  const Conversion structured = ComputeFWP(stance, SumMethod::kStructuredStrict, *dd_, true);
  ASSERT_EQ(structured.status, ConversionStatus::kOk) << structured.diagnostics.message;
  const Conversion generic = ComputeFWP(stance, SumMethod::kGeneric, *qhull);
  ASSERT_EQ(generic.status, ConversionStatus::kOk) << generic.diagnostics.message;
  EXPECT_EQ(structured.h_rep->num_inequalities(), generic.h_rep->num_inequalities());
  EXPECT_EQ(structured.v_rep->num_vertices(), generic.v_rep->num_vertices());
  EXPECT_TRUE(SameFacets(*structured.h_rep, *generic.h_rep, 1e-6));
}

// The shipped HyQ URDF (KDL) gives the analytic stance's FWP when its leg
// masses are ignored, and with them each force polytope moves by J⁻ᵀ g(q).
TEST_F(WrenchPolytopesTest, HyQUrdfStanceMatchesTheAnalyticOne) {
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}});
  std::vector<FootContact> feet;
  for (int i = 0; i < 4; ++i) feet.push_back({urdf.legs()[i]->name(), testing::HyQFeet()[i]});
  const Stance analytic = testing::HyQStance(4, *dd_);
  const Stance massless(Contacts(MakeRobotContacts(urdf, feet, FrictionCone{}, Eigen::Vector3d::Zero())), Eigen::Vector3d::Zero(), *dd_);
  const std::vector<RobotContact> heavy = MakeRobotContacts(urdf, feet, FrictionCone{}, kDefaultGravity);
  const Stance with_masses(Contacts(heavy), Eigen::Vector3d::Zero(), *dd_);
  const Conversion expected = ComputeFWP(analytic, SumMethod::kStructured, *dd_);
  const Conversion fwp = ComputeFWP(massless, SumMethod::kStructured, *dd_);
  ASSERT_EQ(fwp.status, ConversionStatus::kOk) << fwp.diagnostics.message;
  // The URDF leg's IK (NLopt) stops within 1e-10 m of the foot, so rows agree
  // to ~1e-9 relative; b is of order 10³ N.
  EXPECT_EQ(fwp.h_rep->num_inequalities(), expected.h_rep->num_inequalities());
  EXPECT_TRUE(SameFacets(*fwp.h_rep, *expected.h_rep, 1e-6));
  for (int i = 0; i < 4; ++i) {
    const Eigen::VectorXd& g = heavy[i].kinematics.g;
    EXPECT_GT(g.norm(), 1.0) << "the leg's own weight loads its joints";
    const Eigen::Matrix3d J = heavy[i].kinematics.J_WF;
    const Eigen::MatrixXd shifted =
        massless.contacts()[i].actuation.v_rep->vertices().colwise() + J.transpose().lu().solve(g);
    EXPECT_TRUE(testing::SameColumnSet(with_masses.contacts()[i].actuation.v_rep->vertices(), shifted, 1e-9)) << i;
  }
}

TEST_F(WrenchPolytopesTest, HyQAwpIsTheZonotopeOfTheLegGenerators) {
  const Stance stance = testing::HyQStance(4, *dd_);
  const Conversion zonotope = ComputeAWP(stance, SumMethod::kZonotope, *dd_);
  ASSERT_EQ(zonotope.status, ConversionStatus::kOk) << zonotope.diagnostics.message;
  const Conversion structured = ComputeAWP(stance, SumMethod::kStructured, *dd_);
  ASSERT_EQ(structured.status, ConversionStatus::kOk) << structured.diagnostics.message;
  // 12 generators in general position in R⁶: 2·C(12, 5) = 1584 minus merges.
  EXPECT_EQ(zonotope.h_rep->num_inequalities(), 1524);
  EXPECT_TRUE(SameFacets(*zonotope.h_rep, *structured.h_rep, 1e-6));
}

TEST_F(WrenchPolytopesTest, ZonotopeRefusesANonParallelepiped) {
  const Stance stance = testing::HyQStance(2, *dd_);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kZonotope, *dd_);
  EXPECT_EQ(fwp.status, ConversionStatus::kUnsupported);
  std::vector<Contact> contacts = {BoxContact("A", {0.3, 0.2, 0}, {-10, -10, 0}, {10, 10, 50}, 0.5)};
  contacts[0].actuation = testing::MakeLegCone(4, 10.0);
  const Stance cone_leg(contacts, Eigen::Vector3d::Zero(), *dd_);
  const Conversion awp = ComputeAWP(cone_leg, SumMethod::kZonotope, *dd_);
  EXPECT_EQ(awp.status, ConversionStatus::kUnsupported);
  EXPECT_NE(awp.diagnostics.message.find("A is not a parallelepiped"), std::string::npos) << awp.diagnostics.message;
}

TEST_F(WrenchPolytopesTest, ContactsAtOnePointSumTheirBoxes) {
  // Two boxes pushed at the same point: a 3-D sum whose every facet is two
  // parallel rectangles (a degenerate facet, its ridges enumerated), and
  // which is the box of the summed bounds pushed there.
  const Eigen::Vector3d p(0.3, 0.2, -0.5);
  const Stance pair({BoxContact("a", p, {-40, -30, 100}, {50, 20, 300}, 1000.0),
                     BoxContact("b", p, {-10, -5, 50}, {20, 35, 80}, 1000.0)},
                    Eigen::Vector3d::Zero(), *dd_);
  const Stance summed({BoxContact("a+b", p, {-50, -35, 150}, {70, 55, 380}, 1000.0)}, Eigen::Vector3d::Zero(), *dd_);
  const Conversion fwp = ComputeFWP(pair, SumMethod::kStructuredStrict, *dd_, true);
  const Conversion box = ComputeFWP(summed, SumMethod::kStructuredStrict, *dd_);
  ASSERT_EQ(fwp.status, ConversionStatus::kOk) << fwp.diagnostics.message;
  ASSERT_EQ(box.status, ConversionStatus::kOk) << box.diagnostics.message;
  EXPECT_EQ(fwp.dimension(), 3);
  EXPECT_EQ(fwp.h_rep->num_inequalities(), 6);
  EXPECT_EQ(fwp.v_rep->num_vertices(), 8);
  EXPECT_TRUE(SameFacets(*fwp.h_rep, *box.h_rep, 1e-9));
  EXPECT_TRUE(IsCorrectHRepresentation(VertexSums(pair, &ContactSets::feasible), fwp, 2));
}

TEST_F(WrenchPolytopesTest, LargeFrictionTurnsTheFwpIntoTheAwp) {
  // Boxes that push only upwards lie inside a cone with μ = 1000.
  std::vector<Contact> contacts;
  const Eigen::Vector3d feet[] = {{0.3, 0.2, -0.5}, {0.3, -0.2, -0.5}, {-0.3, 0.2, -0.5}};
  for (int i = 0; i < 3; ++i) {
    contacts.push_back(BoxContact("leg" + std::to_string(i), feet[i], {-40, -30, 100}, {50, 20, 300}, 1000.0));
  }
  const Stance stance(contacts, Eigen::Vector3d::Zero(), *dd_);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd_);
  const Conversion awp = ComputeAWP(stance, SumMethod::kZonotope, *dd_);
  ASSERT_EQ(fwp.status, ConversionStatus::kOk);
  ASSERT_EQ(awp.status, ConversionStatus::kOk);
  EXPECT_TRUE(SameFacets(*fwp.h_rep, *awp.h_rep, 1e-6));
}

TEST_F(WrenchPolytopesTest, LargeTorqueLimitsTurnTheFwpIntoTheCwcNearTheOrigin) {
  std::vector<Contact> contacts;
  const Eigen::Vector3d feet[] = {{0.3, 0.2, -0.5}, {0.3, -0.2, -0.45}, {-0.3, 0.0, -0.5}};
  for (int i = 0; i < 3; ++i) {
    contacts.push_back(BoxContact("leg" + std::to_string(i), feet[i], Eigen::Vector3d::Constant(-1e4),
                                  Eigen::Vector3d::Constant(1e4), 0.6));
    contacts.back().friction.f_max = 200.0;
  }
  const Stance stance(contacts, Eigen::Vector3d::Zero(), *dd_);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd_);
  const Conversion cwc = ComputeCWC(stance, *dd_);
  ASSERT_EQ(fwp.status, ConversionStatus::kOk) << fwp.diagnostics.message;
  ASSERT_EQ(cwc.status, ConversionStatus::kUnbounded) << cwc.diagnostics.message;
  // Every CWC facet (through the origin) is a facet of the bounded FWP.
  for (int f = 0; f < cwc.h_rep->num_inequalities(); ++f) {
    bool found = false;
    for (int g = 0; g < fwp.h_rep->num_inequalities() && !found; ++g) {
      found = (fwp.h_rep->A().row(g) - cwc.h_rep->A().row(f)).norm() < 1e-9 && std::abs(fwp.h_rep->b()[g]) < 1e-6;
    }
    EXPECT_TRUE(found) << "CWC facet " << f;
  }
}

TEST_F(WrenchPolytopesTest, CwcContainsEveryMappedEdgeAndNothingBelowTheGround) {
  const Stance stance = testing::HyQStance(4, *dd_);
  const Conversion cwc = ComputeCWC(stance, *dd_);
  ASSERT_TRUE(cwc.succeeded()) << cwc.diagnostics.message;
  EXPECT_EQ(cwc.status, ConversionStatus::kUnbounded);
  for (int i = 0; i < stance.num_contacts(); ++i) {
    for (Eigen::Index j = 0; j < stance.contacts()[i].cone_edges.cols(); ++j) {
      EXPECT_TRUE(cwc.h_rep->Contains(stance.G(i) * stance.contacts()[i].cone_edges.col(j), 1e-9));
    }
  }
  Eigen::Matrix<double, 6, 1> pull = Eigen::Matrix<double, 6, 1>::Zero();
  pull[2] = -1.0;
  EXPECT_FALSE(cwc.h_rep->Contains(pull, 1e-9));
}

TEST_F(WrenchPolytopesTest, LegThatCannotPushEmptiesTheFwpWithItsName) {
  std::vector<Contact> contacts = {BoxContact("LF", {0.3, 0.2, -0.5}, {-10, -10, -50}, {10, 10, -5}, 0.8),
                                   BoxContact("RF", {0.3, -0.2, -0.5}, {-10, -10, 0}, {10, 10, 50}, 0.8)};
  const Stance stance(contacts, Eigen::Vector3d::Zero(), *dd_);
  EXPECT_EQ(stance.EmptyContacts(), std::vector<std::string>{"LF"});
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd_);
  EXPECT_EQ(fwp.status, ConversionStatus::kEmpty);
  EXPECT_NE(fwp.diagnostics.message.find("LF"), std::string::npos) << fwp.diagnostics.message;
  EXPECT_TRUE(fwp.h_rep->IsEmpty());
}

// A stance whose walk meets a tie it cannot settle (found by the stance
// optimiser's sweep: HyQ on feet symmetric about y = 0, body moved by
// (−0.1, 0, 0.05) m). kStructured would hand it to the generic hull, which
// takes minutes with dd's exact fallback; kStructuredStrict answers at once,
// and still agrees with kStructured wherever the walk succeeds.
TEST_F(WrenchPolytopesTest, TheStrictStructuredSumNeverRunsTheGenericHull) {
  const Robot hyq = MakeHyQ(Eigen::Vector3d(60, 90, 90));
  auto stance_at = [&](const Eigen::Vector3d& shift) {
    std::vector<FootContact> feet = {{"LF", {0.33, 0.22, -0.55}}, {"RF", {0.33, -0.22, -0.55}},
                                     {"LH", {-0.28, 0.22, -0.55}}, {"RH", {-0.28, -0.22, -0.55}}};
    for (FootContact& foot : feet) foot.p_WF -= shift;
    return Stance(Contacts(MakeRobotContacts(hyq, feet, FrictionCone{}, kDefaultGravity)), Eigen::Vector3d::Zero(), *dd_);
  };
  const Conversion tie = ComputeFWP(stance_at({-0.1, 0.0, 0.05}), SumMethod::kStructuredStrict, *dd_);
  if (tie.status == ConversionStatus::kNumericalFailure) {
    EXPECT_EQ(tie.diagnostics.message.find("generic"), std::string::npos) << tie.diagnostics.message;
  } else {
    EXPECT_EQ(tie.status, ConversionStatus::kOk);  // the walk has learnt to settle it
  }
  const Stance ordinary = stance_at({0.02, 0.01, 0.0});
  const Conversion strict = ComputeFWP(ordinary, SumMethod::kStructuredStrict, *dd_);
  const Conversion structured = ComputeFWP(ordinary, SumMethod::kStructured, *dd_);
  ASSERT_EQ(strict.status, ConversionStatus::kOk);
  ASSERT_EQ(structured.status, ConversionStatus::kOk);
  EXPECT_EQ(strict.h_rep->num_inequalities(), structured.h_rep->num_inequalities());
  EXPECT_EQ(ToString(SumMethod::kStructuredStrict), "structured_strict");
}

TEST_F(WrenchPolytopesTest, UnboundedActuationNeedsTheGenericSum) {
  Eigen::MatrixXd J(3, 2);
  J << 0.3, 0.1, 0.0, 0.0, -0.2, 0.25;
  Contact c{"two_joint", {0.3, 0.2, -0.5},
            ActuationHRepresentation(J, Eigen::Vector2d::Zero(), Eigen::Vector2d(-40, -40), Eigen::Vector2d(40, 40)),
            FrictionCone{}};
  const Stance stance({c}, Eigen::Vector3d::Zero(), *dd_);
  const Conversion structured = ComputeAWP(stance, SumMethod::kStructured, *dd_);
  EXPECT_EQ(structured.status, ConversionStatus::kUnsupported);
  const Conversion generic = ComputeAWP(stance, SumMethod::kGeneric, *dd_);
  EXPECT_EQ(generic.status, ConversionStatus::kUnbounded);
  // Its friction-limited set is bounded again only if the cone bounds it: the
  // line along e_y meets the cone's apex only, so F is bounded.
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd_);
  EXPECT_EQ(fwp.status, ConversionStatus::kOk) << fwp.diagnostics.message;
}

TEST_F(WrenchPolytopesTest, BadContactsAreRejectedWithTheirName) {
  std::vector<Contact> contacts = {BoxContact("LH", {0.3, 0.2, -0.5}, {-10, -10, 0}, {10, 10, 50}, -0.1)};
  try {
    const Stance stance(contacts, Eigen::Vector3d::Zero(), *dd_);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact 'LH'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Stance({}, Eigen::Vector3d::Zero(), *dd_), std::invalid_argument);
  contacts[0].friction.mu = 0.5;
  contacts[0].p_WC.x() = std::nan("");
  EXPECT_THROW(Stance(contacts, Eigen::Vector3d::Zero(), *dd_), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
