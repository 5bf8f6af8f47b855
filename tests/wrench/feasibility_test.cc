#include "actpoly/wrench/feasibility.h"

#include <gtest/gtest.h>

#include <random>

#include "actpoly/geometry/containment_index.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "glpk_lp.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

constexpr double kHyQMass = 85.0;

Wrench Unit(int i) { return Wrench::Unit(i); }

HPolytope Box6(double half) {
  return HPolytope::MakeBox(Eigen::VectorXd::Constant(6, -half), Eigen::VectorXd::Constant(6, half));
}

TEST(FeasibilityTest, RequiredWrenchHoldsTheWeightAboutTheReferencePoint) {
  const Wrench w = RequiredWrench(10.0, Eigen::Vector3d(0.1, -0.2, 0.5), Eigen::Vector3d::Zero());
  EXPECT_NEAR(w[2], 98.1, 1e-12);
  EXPECT_NEAR(w[3], -0.2 * 98.1, 1e-12);  // (c × F)_x = c_y F_z
  EXPECT_NEAR(w[4], -0.1 * 98.1, 1e-12);  // (c × F)_y = −c_x F_z
  const Wrench accelerating = RequiredWrench(10.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kDefaultGravity,
                                             Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 2));
  EXPECT_NEAR(accelerating[0], 10.0, 1e-12);
  EXPECT_NEAR(accelerating[5], 2.0, 1e-12);
  EXPECT_THROW(RequiredWrench(0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(RequiredWrench(1.0, Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(FeasibilityTest, MarginIsTheDistanceToABoxInTheScaledMetric) {
  const HPolytope box = Box6(1.0);
  Wrench w;
  w << 0.5, -0.2, 0.1, 0.3, 0.0, 0.05;
  const WrenchMargin unscaled = Margin(box, w);
  EXPECT_NEAR(unscaled.margin, 0.5, 1e-15);
  EXPECT_EQ(box.A().row(unscaled.closest_facet).dot(Unit(0)), 1.0);
  // L = 4: moment rows [0 ; 4 e_j] have length 4, so moment slack counts a quarter.
  const WrenchMargin scaled = Margin(box, w, 4.0);
  EXPECT_NEAR(scaled.margin, (1.0 - 0.3) / 4.0, 1e-15);
  EXPECT_EQ(scaled.characteristic_length, 4.0);
  EXPECT_NEAR(Margin(box, 3.0 * Unit(1)).margin, -2.0, 1e-15);
  EXPECT_THROW((void)Margin(box, w, 0.0), std::invalid_argument);
}

TEST(FeasibilityTest, MarginOnAZonotopeMatchesItsClosedForm) {
  // The zonotope [−1,1]·g₁ + … with orthogonal generators is a box rotated:
  // its margin at c + Σ s_j g_j is min_j (1 − |s_j|)·‖g_j‖.
  Eigen::Matrix<double, 6, 6> Q = Eigen::Matrix<double, 6, 6>::Identity();
  Q.topLeftCorner<2, 2>() << std::cos(0.3), -std::sin(0.3), std::sin(0.3), std::cos(0.3);
  const Eigen::Matrix<double, 6, 1> lengths = (Eigen::Matrix<double, 6, 1>() << 2, 3, 1, 4, 5, 6).finished();
  const Eigen::MatrixXd A = (Eigen::MatrixXd(12, 6) << Q.transpose(), -Q.transpose()).finished();
  Eigen::VectorXd b(12);
  b << lengths, lengths;
  const HPolytope zonotope(A, b);
  Eigen::Matrix<double, 6, 1> s;
  s << 0.5, -0.9, 0.1, 0.0, 0.2, 0.3;
  const Wrench w = Q * lengths.cwiseProduct(s);
  const double expected = ((Eigen::Matrix<double, 6, 1>::Ones() - s.cwiseAbs()).cwiseProduct(lengths)).minCoeff();
  EXPECT_NEAR(Margin(zonotope, w).margin, expected, 1e-12);
}

TEST(FeasibilityTest, MaxScalingFindsTheBoundaryAlongARay) {
  const HPolytope box = Box6(2.0);
  EXPECT_NEAR(MaxScaling(box, 0.5 * Unit(3)), 4.0, 1e-15);
  const HPolytope shifted = HPolytope::MakeBox(Eigen::VectorXd::Constant(6, 1.0), Eigen::VectorXd::Constant(6, 2.0));
  EXPECT_EQ(MaxScaling(shifted, Unit(0)), -1.0);
}

TEST(FeasibilityTest, ContainsBatchAgreesWithContains) {
  const HPolytope box = Box6(1.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> entry(-1.3, 1.3);
  Eigen::MatrixXd W(6, 500);
  for (Eigen::Index i = 0; i < W.size(); ++i) W.data()[i] = entry(rng);
  const std::vector<bool> inside = ContainsBatch(box, W, 1e-12);
  for (Eigen::Index j = 0; j < W.cols(); ++j) EXPECT_EQ(inside[j], box.Contains(W.col(j), 1e-12));
}

class LiftedLpTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dd_ = MakeBackend("dd").release();
    stance_ = new Stance(testing::HyQStance(4, *dd_));
    fwp_ = new HPolytope(*ComputeFWP(*stance_, SumMethod::kStructured, *dd_).h_rep);
  }
  static void TearDownTestSuite() {
    delete fwp_;
    delete stance_;
    delete dd_;
  }
  static ConversionBackend* dd_;
  static Stance* stance_;
  static HPolytope* fwp_;
};
ConversionBackend* LiftedLpTest::dd_ = nullptr;
Stance* LiftedLpTest::stance_ = nullptr;
HPolytope* LiftedLpTest::fwp_ = nullptr;

TEST_F(LiftedLpTest, HRepLiftedLpAndGlpkAgreeOnThousandsOfWrenches) {
  const Wrench standing = RequiredWrench(kHyQMass, Eigen::Vector3d(0.0, 0.0, 0.0), stance_->p_WO());
  const LiftedSystem system = MakeLiftedSystem(*stance_);
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  LiftedLp warm(*stance_);  // one LP for the whole stream, warm-started
  const ContainmentIndex index(*fwp_, standing);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Wrench w;
    for (int i = 0; i < 6; ++i) w[i] = standing[i] + (i < 3 ? 200.0 : 50.0) * normal(rng);
    // Clearly inside or outside (the boundary band is tested below).
    const WrenchMargin m = Margin(*fwp_, w);
    if (std::abs(m.margin) < 1e-6) continue;
    const bool by_h = m.margin > 0;
    EXPECT_EQ(index.Contains(w, 1e-9), fwp_->Contains(w, 1e-9)) << "trial " << trial;
    const LiftedContainment lifted = ContainsLifted(*stance_, w);
    ASSERT_NE(lifted.status, LpStatus::kIterationLimit);
    EXPECT_EQ(lifted.feasible, by_h) << "trial " << trial << ", margin " << m.margin;
    const LiftedContainment streamed = warm.Contains(w);
    EXPECT_EQ(streamed.feasible, by_h) << "trial " << trial << ", margin " << m.margin;
    if (streamed.feasible && lifted.feasible) {
      EXPECT_NEAR(streamed.slack, lifted.slack, 1e-6) << trial;
    }
    const LinearProgramResult glpk =
        testing::SolveWithGlpk(Eigen::VectorXd::Zero(system.A.cols()), system.A, system.b, system.G, w);
    EXPECT_EQ(glpk.status == LpStatus::kOptimal, by_h) << "trial " << trial << ", margin " << m.margin;
    (by_h ? inside : outside)++;
  }
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 300);
}

TEST_F(LiftedLpTest, BoundaryWrenchesAreDecidedWithinAnExplicitTolerance) {
  const Wrench standing = RequiredWrench(kHyQMass, Eigen::Vector3d(0.02, -0.01, 0.0), stance_->p_WO());
  ASSERT_GT(Margin(*fwp_, standing).margin, 0.0);
  std::mt19937 rng(12);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    Wrench d;
    for (int i = 0; i < 6; ++i) d[i] = normal(rng);
    // The exit point along the ray from the standing wrench.
    double s = INFINITY;
    for (int j = 0; j < fwp_->num_inequalities(); ++j) {
      const double rate = fwp_->A().row(j).dot(d);
      if (rate > 0) s = std::min(s, (fwp_->b()[j] - fwp_->A().row(j).dot(standing)) / rate);
    }
    const Wrench boundary = standing + s * d;
    const Wrench in = standing + (s - 1e-9 * s) * d;   // within 1e-9 of the boundary, inside
    const Wrench out = standing + (s + 1e-6 * s) * d;  // just outside, beyond the LP tolerance
    EXPECT_TRUE(fwp_->Contains(boundary, 1e-9));
    EXPECT_TRUE(fwp_->Contains(in, 0.0));
    EXPECT_TRUE(ContainsLifted(*stance_, in).feasible) << trial;
    EXPECT_FALSE(fwp_->Contains(out, 0.0));
    EXPECT_FALSE(ContainsLifted(*stance_, out).feasible) << trial;
  }
}

TEST_F(LiftedLpTest, ContactForcesRealiseTheWrenchWithinEveryLimit) {
  const Wrench w = RequiredWrench(kHyQMass, Eigen::Vector3d(0.05, 0.02, 0.0), stance_->p_WO());
  const LiftedContainment lifted = ContainsLifted(*stance_, w);
  ASSERT_TRUE(lifted.feasible);
  Wrench total = Wrench::Zero();
  for (int i = 0; i < stance_->num_contacts(); ++i) {
    const ContactSets& c = stance_->contacts()[i];
    total += stance_->G(i) * lifted.forces[i];
    EXPECT_TRUE(c.cone.Contains(lifted.forces[i], 1e-9)) << c.name;
    EXPECT_TRUE(c.actuation.h_rep->Contains(lifted.forces[i], 1e-9)) << c.name;
  }
  EXPECT_LT((total - w).norm(), 1e-8);
  EXPECT_GT(lifted.slack, 0.0);
}

TEST_F(LiftedLpTest, TheClosestFacetNamesTheLimitsThatBind) {
  const Wrench w = RequiredWrench(kHyQMass, Eigen::Vector3d(0.0, 0.0, 0.0), stance_->p_WO());
  const WrenchMargin m = Margin(*fwp_, w);
  ASSERT_GE(m.closest_facet, 0);
  const std::vector<BindingLimits> limits = BindingLimitsOnFacet(*stance_, fwp_->A().row(m.closest_facet).transpose());
  ASSERT_EQ(limits.size(), 4u);
  int binding = 0;
  for (const BindingLimits& l : limits) binding += l.torque_limits + l.friction_faces;
  // A facet of a 6-D sum of 3-D sets is cut out by at least one limit of some leg.
  EXPECT_GT(binding, 0);
}

// MakeLiftedSystem from the contacts, when it applies.
std::optional<LiftedSystem> Direct(const std::vector<Contact>& contacts, const Eigen::Vector3d& p_WO) {
  LiftedSystem system;
  if (!MakeLiftedSystem(contacts, p_WO, system)) return std::nullopt;
  return system;
}

// The lifted system straight from the contacts is the Stance's, bit for
// bit — written into fresh storage or into a system of another stance, the
// contacts' friction cones different or shared — and a contact whose P is no
// parallelepiped leaves it to the Stance.
TEST(LiftedSystemTest, FromTheContactsItIsTheStancesWithoutConversions) {
  const auto dd = MakeBackend("dd");
  std::mt19937_64 rng(5);
  LiftedSystem reused;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Contact> contacts;
    for (int i = 0; i < 1 + trial % 4; ++i) contacts.push_back(testing::RandomContact(i, rng));
    if (trial % 2 == 1) {
      for (Contact& c : contacts) c.friction = contacts[0].friction;
    }
    const Eigen::Vector3d p_WO(0.01 * trial, -0.02, 0.1);
    const std::optional<LiftedSystem> direct = Direct(contacts, p_WO);
    ASSERT_TRUE(direct);
    ASSERT_TRUE(MakeLiftedSystem(contacts, p_WO, reused));
    const LiftedSystem expected = MakeLiftedSystem(Stance(contacts, p_WO, *dd));
    for (const LiftedSystem* system : {&*direct, static_cast<const LiftedSystem*>(&reused)}) {
      EXPECT_EQ(system->A, expected.A) << trial;
      EXPECT_EQ(system->b, expected.b);
      EXPECT_EQ(system->G, expected.G);
      EXPECT_EQ(system->lower, expected.lower);
      EXPECT_EQ(system->upper, expected.upper);
      EXPECT_EQ(system->first_row, expected.first_row);
    }
  }
  std::vector<Contact> contacts = {testing::RandomContact(0, rng)};
  const HPolytope P = contacts[0].actuation;
  contacts[0].actuation = HPolytope(P.A().topRows(4), P.b().head(4));  // unbounded: a two-joint leg
  EXPECT_FALSE(Direct(contacts, Eigen::Vector3d::Zero()));
  contacts[0].friction.mu = -1.0;
  contacts[0].actuation = P;
  EXPECT_THROW(Direct(contacts, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(Direct(std::vector<Contact>{}, Eigen::Vector3d::Zero()), std::invalid_argument);
}

// LiftedLp::Update: the next stance's LP from the last basis answers as a
// fresh one; another shape is refused.
TEST(LiftedSystemTest, AnUpdatedLiftedLpAnswersAsAFreshOne) {
  std::mt19937_64 rng(8);
  std::vector<Contact> contacts;
  for (int i = 0; i < 4; ++i) contacts.push_back(testing::RandomContact(i, rng));
  LiftedLp lp(*Direct(contacts, Eigen::Vector3d::Zero()), 1e9);
  const Wrench w = RequiredWrench(kHyQMass, Eigen::Vector3d(0.01, 0.0, 0.0), Eigen::Vector3d::Zero(), kDefaultGravity);
  (void)lp.Contains(w);
  for (int step = 1; step <= 10; ++step) {
    for (Contact& c : contacts) c.p_WC.x() += 0.002;  // the feet drift
    const LiftedSystem system = *Direct(contacts, Eigen::Vector3d::Zero());
    ASSERT_TRUE(lp.Fits(system));
    lp.Update(system, 1e9);
    const LiftedContainment warm = lp.Contains(w);
    const LiftedContainment fresh = LiftedLp(system, 1e9).Contains(w);
    ASSERT_EQ(warm.status, fresh.status);
    EXPECT_EQ(warm.feasible, fresh.feasible);
    EXPECT_NEAR(warm.slack, fresh.slack, 1e-9 * std::max(1.0, std::abs(fresh.slack))) << step;
  }
  contacts.pop_back();
  const LiftedSystem three = *Direct(contacts, Eigen::Vector3d::Zero());
  EXPECT_FALSE(lp.Fits(three));
  EXPECT_THROW(lp.Update(three, 1e9), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
