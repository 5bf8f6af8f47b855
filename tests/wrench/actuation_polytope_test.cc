#include "actpoly/wrench/actuation_polytope.h"

#include <gtest/gtest.h>

#include "actpoly/geometry/operations.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/wrench/friction_cone.h"
#include "compare.h"

namespace actpoly {
namespace {

using testing::SameColumnSet;
using testing::SameFacets;

constexpr ActuationMethod kAllMethods[] = {ActuationMethod::kVertexMapping, ActuationMethod::kPseudoInverse,
                                           ActuationMethod::kChiacchio, ActuationMethod::kHRep};

LegKinematics HyQStance(const HyQLeg& leg, const Eigen::Vector3d& p_WF) {
  const IkResult ik = leg.InverseKinematics(p_WF);
  EXPECT_TRUE(ik.ok()) << ik.message;
  LegKinematics k = leg.MakeKinematics();
  leg.Compute(ik.q, k);
  return k;
}

TEST(ActuationPolytopeTest, HyQLegIsAParallelepipedByEveryMethod) {
  const HyQLeg leg(HyQLegName::kLF, HyQDefaultTorqueLimits());
  const LegKinematics k = HyQStance(leg, Eigen::Vector3d(0.35, 0.25, -0.55));
  const auto backend = MakeBackend("dd");
  std::optional<VPolytope> reference;
  for (ActuationMethod method : kAllMethods) {
    const ActuationPolytope P = ComputeActuationPolytope(k.J_WF, k.g, leg.tau_min(), leg.tau_max(), method, *backend);
    ASSERT_EQ(P.status, ActuationStatus::kOk) << ToString(method) << ": " << P.message;
    ASSERT_EQ(P.polytope.status, ConversionStatus::kOk);
    EXPECT_EQ(P.polytope.v_rep->num_vertices(), 8) << ToString(method);
    EXPECT_EQ(P.polytope.h_rep->num_inequalities(), 6) << ToString(method);
    if (!reference) reference = *P.polytope.v_rep;
    EXPECT_TRUE(SameColumnSet(P.polytope.v_rep->vertices(), reference->vertices(), 1e-9)) << ToString(method);
  }
}

TEST(ActuationPolytopeTest, VerticesMapBackToTorqueBoxCorners) {
  const HyQLeg leg(HyQLegName::kRH, HyQDefaultTorqueLimits());
  const LegKinematics k = HyQStance(leg, Eigen::Vector3d(-0.35, -0.25, -0.5));
  const Eigen::Vector3d g(3.0, -5.0, 8.0);  // a leg weight, so the box is off-centre
  const auto backend = MakeBackend("dd");
  const ActuationPolytope P =
      ComputeActuationPolytope(k.J_WF, g, leg.tau_min(), leg.tau_max(), ActuationMethod::kVertexMapping, *backend);
  ASSERT_EQ(P.status, ActuationStatus::kOk);
  const Eigen::MatrixXd& V = P.polytope.v_rep->vertices();
  for (Eigen::Index c = 0; c < V.cols(); ++c) {
    const Eigen::Vector3d tau = g - k.J_WF.transpose() * V.col(c);
    EXPECT_LT(((tau.cwiseAbs() - leg.tau_max()).cwiseAbs()).maxCoeff(), 1e-9) << tau.transpose();
  }
}

TEST(ActuationPolytopeTest, TwoJointLegIsUnboundedAndVertexMethodsSayWhy) {
  Eigen::MatrixXd J(3, 2);
  J << 0.3, 0.1, 0.0, 0.0, -0.2, 0.25;
  const Eigen::Vector2d g = Eigen::Vector2d::Zero(), tau(40, 40);
  const auto backend = MakeBackend("dd");
  const ActuationPolytope P = ComputeActuationPolytope(J, g, -tau, tau, ActuationMethod::kHRep, *backend);
  ASSERT_EQ(P.status, ActuationStatus::kOk);
  EXPECT_EQ(P.polytope.status, ConversionStatus::kUnbounded);
  ASSERT_EQ(P.polytope.v_rep->num_rays(), 2);  // the line ker Jᵀ = span(e_y) as ± rays
  EXPECT_LT(std::abs(std::abs(P.polytope.v_rep->rays()(1, 0)) - 1.0), 1e-12);
  for (ActuationMethod method :
       {ActuationMethod::kVertexMapping, ActuationMethod::kPseudoInverse, ActuationMethod::kChiacchio}) {
    const ActuationPolytope Q = ComputeActuationPolytope(J, g, -tau, tau, method, *backend);
    EXPECT_EQ(Q.status, ActuationStatus::kNotApplicable) << ToString(method);
    EXPECT_NE(Q.message.find("rank 3"), std::string::npos) << Q.message;
  }
}

TEST(ActuationPolytopeTest, StretchedLegIsIllConditionedForVertexMappingButHRepStaysRight) {
  // HFE and KFE columns nearly parallel: the leg is almost fully stretched.
  Eigen::Matrix3d J;
  J << 0.0, -0.69, -0.34, 0.5, 0.0, 0.0, 0.1, 1e-9, 1e-9 + 1e-17;
  const Eigen::Vector3d g = Eigen::Vector3d::Zero(), tau(50, 100, 100);
  const auto backend = MakeBackend("dd");
  const ActuationPolytope V = ComputeActuationPolytope(J, g, -tau, tau, ActuationMethod::kVertexMapping, *backend);
  EXPECT_NE(V.status, ActuationStatus::kOk);
  EXPECT_GT(V.condition_number, kMaxConditionNumber);
  const ActuationPolytope H = ComputeActuationPolytope(J, g, -tau, tau, ActuationMethod::kHRep, *backend);
  ASSERT_EQ(H.status, ActuationStatus::kOk);
  ASSERT_TRUE(H.polytope.succeeded());
  // Whatever the backend returns satisfies the torque limits.
  if (H.polytope.v_rep) {
    for (Eigen::Index c = 0; c < H.polytope.v_rep->num_vertices(); ++c) {
      const Eigen::Vector3d t = -J.transpose() * H.polytope.v_rep->vertices().col(c);
      EXPECT_TRUE((t.cwiseAbs().array() <= tau.array() * (1 + 1e-6)).all()) << t.transpose();
    }
  }
}

TEST(ActuationPolytopeTest, JointThatCannotPushIsDroppedOrEmpties) {
  Eigen::Matrix3d J;
  J << 0.3, 0.0, 0.1, 0.0, 0.0, 0.2, -0.1, 0.0, 0.3;
  const auto backend = MakeBackend("dd");
  const Eigen::Vector3d tau(10, 10, 10);
  const HPolytope holds = ActuationHRepresentation(J, Eigen::Vector3d(0, 5, 0), -tau, tau);
  EXPECT_EQ(holds.num_inequalities(), 4);
  EXPECT_TRUE(ActuationHRepresentation(J, Eigen::Vector3d(0, 15, 0), -tau, tau).IsEmpty());
}

// Leg A of examples/scenarios/jacobians.json intersected with its friction
// cone: 9 vertices by dd and cdd_exact. CGAL's inexact halfspace
// intersection finds 5; it must say that it failed, and the exact kernel
// must agree with dd.
TEST(ActuationPolytopeTest, EveryBackendFindsTheJacobianExampleLegOrSaysItFailed) {
  Eigen::Matrix3d J;
  J << 0.0, -0.45, -0.2, 0.4, 0.0, 0.0, 0.0, -0.1, -0.3;
  const Eigen::Vector3d limit = Eigen::Vector3d::Constant(60.0);
  const HPolytope F =
      Intersection(ActuationHRepresentation(J, Eigen::Vector3d::Zero(), -limit, limit), FrictionCone{}.ToHPolytope());
  const Conversion reference = ToVRepresentation(F, *MakeBackend("dd"));
  ASSERT_TRUE(reference.succeeded());
  ASSERT_EQ(reference.v_rep->num_vertices(), 9);
  for (const std::string& name : KnownBackends()) {
    SCOPED_TRACE(name);
    const Conversion result = ToVRepresentation(F, *MakeBackend(name));
    if (!result.succeeded()) {
      EXPECT_FALSE(result.diagnostics.message.empty());
      EXPECT_NE(name, "cgal_exact");
      continue;
    }
    EXPECT_TRUE(SameColumnSet(result.v_rep->vertices(), reference.v_rep->vertices(), 1e-7));
  }
}

TEST(ActuationPolytopeTest, BadInputNamesTheArgument) {
  const auto backend = MakeBackend("dd");
  const Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d z = Eigen::Vector3d::Zero(), tau(1, 1, 1);
  auto message = [&](auto&& call) -> std::string {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message([&] {
              (void)ComputeActuationPolytope(J, z, tau, -tau, ActuationMethod::kHRep, *backend);
            }).find("tau_min[0] = 1 exceeds tau_max[0] = -1"),
            std::string::npos);
  EXPECT_NE(message([&] {
              (void)ComputeActuationPolytope(J, Eigen::Vector2d(0, 0), -tau, tau, ActuationMethod::kHRep, *backend);
            }).find("g has size 2"),
            std::string::npos);
  Eigen::Matrix3d bad = J;
  bad(1, 2) = std::nan("");
  EXPECT_NE(message([&] {
              (void)ComputeActuationPolytope(bad, z, -tau, tau, ActuationMethod::kHRep, *backend);
            }).find("J(1, 2)"),
            std::string::npos);
  EXPECT_THROW(ParseActuationMethod("lagrange"), std::invalid_argument);
  EXPECT_EQ(ParseActuationMethod("chiacchio"), ActuationMethod::kChiacchio);
}

}  // namespace
}  // namespace actpoly
