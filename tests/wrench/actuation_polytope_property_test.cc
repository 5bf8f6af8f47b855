// Property tests for the four actuation-polytope methods:
// random Jacobians and torque limits, n = 2…7.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <random>

#include "actpoly/wrench/actuation_polytope.h"
#include "compare.h"

namespace actpoly {
namespace {

using testing::SameColumnSet;
using testing::SameFacets;

struct RandomLeg {
  Eigen::MatrixXd J;
  Eigen::VectorXd g, tau_min, tau_max;
};

// Jacobian entries of order 0.3 m, torque limits of order 100 N·m, a gravity
// term inside the box.
RandomLeg MakeRandomLeg(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> entry(-0.4, 0.4), limit(20.0, 150.0), unit(0.0, 1.0);
  RandomLeg leg{Eigen::MatrixXd(3, n), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < leg.J.size(); ++i) leg.J.data()[i] = entry(rng);
  for (int j = 0; j < n; ++j) {
    leg.tau_max[j] = limit(rng);
    leg.tau_min[j] = -limit(rng);
    leg.g[j] = leg.tau_min[j] + unit(rng) * (leg.tau_max[j] - leg.tau_min[j]);
  }
  return leg;
}

// Vertices lose about log10(κ) digits: compare relative to their size and κ.
double VertexTolerance(const ActuationPolytope& P) {
  return 1e-10 * P.condition_number * std::max(1.0, P.polytope.v_rep->vertices().cwiseAbs().maxCoeff());
}

ActuationPolytope Compute(const RandomLeg& leg, ActuationMethod method) {
  static const auto backend = MakeBackend("dd");
  return ComputeActuationPolytope(leg.J, leg.g, leg.tau_min, leg.tau_max, method, *backend);
}

RC_GTEST_PROP(ActuationPolytopePropertyTest, ThreeJointsAllFourMethodsAgree, ()) {
  const RandomLeg leg = MakeRandomLeg(3, *rc::gen::arbitrary<std::uint64_t>());
  const ActuationPolytope reference = Compute(leg, ActuationMethod::kHRep);
  RC_ASSERT(reference.status == ActuationStatus::kOk);
  RC_PRE(reference.condition_number < 1e4);
  for (ActuationMethod method :
       {ActuationMethod::kVertexMapping, ActuationMethod::kPseudoInverse, ActuationMethod::kChiacchio}) {
    const ActuationPolytope P = Compute(leg, method);
    RC_ASSERT(P.status == ActuationStatus::kOk);
    RC_ASSERT(P.polytope.v_rep->num_vertices() == 8);
    RC_ASSERT(SameColumnSet(P.polytope.v_rep->vertices(), reference.polytope.v_rep->vertices(),
                            VertexTolerance(reference)));
    RC_ASSERT(SameFacets(*P.polytope.h_rep, *reference.polytope.h_rep, 1e-7));
  }
}

RC_GTEST_PROP(ActuationPolytopePropertyTest, RedundantLegChiacchioIsExactAndPseudoInverseContainsIt, ()) {
  const int n = *rc::gen::inRange(4, 8);
  const RandomLeg leg = MakeRandomLeg(n, *rc::gen::arbitrary<std::uint64_t>());
  const ActuationPolytope exact = Compute(leg, ActuationMethod::kHRep);
  const ActuationPolytope chiacchio = Compute(leg, ActuationMethod::kChiacchio);
  const ActuationPolytope pinv = Compute(leg, ActuationMethod::kPseudoInverse);
  RC_ASSERT(exact.status == ActuationStatus::kOk);
  RC_PRE(exact.condition_number < 1e4);
  RC_ASSERT(chiacchio.status == ActuationStatus::kOk);
  RC_ASSERT(pinv.status == ActuationStatus::kOk);
  RC_ASSERT(SameColumnSet(chiacchio.polytope.v_rep->vertices(), exact.polytope.v_rep->vertices(),
                          VertexTolerance(exact)));
  const HPolytope& superset = *pinv.polytope.h_rep;
  const double tol = 1e-7 * leg.tau_max.cwiseAbs().maxCoeff();
  for (Eigen::Index c = 0; c < exact.polytope.v_rep->num_vertices(); ++c) {
    RC_ASSERT(superset.Contains(exact.polytope.v_rep->vertices().col(c), tol));
  }
  const ActuationPolytope mapping = Compute(leg, ActuationMethod::kVertexMapping);
  RC_ASSERT(mapping.status == ActuationStatus::kNotApplicable);
}

RC_GTEST_PROP(ActuationPolytopePropertyTest, FewerThanThreeJointsGiveAnUnboundedPolyhedron, ()) {
  const int n = *rc::gen::inRange(1, 3);
  const RandomLeg leg = MakeRandomLeg(n, *rc::gen::arbitrary<std::uint64_t>());
  const ActuationPolytope P = Compute(leg, ActuationMethod::kHRep);
  RC_ASSERT(P.status == ActuationStatus::kOk);
  RC_ASSERT(P.polytope.status == ConversionStatus::kUnbounded);
  // Every ray is in ker Jᵀ (moves no joint).
  const Eigen::MatrixXd& R = P.polytope.v_rep->rays();
  RC_ASSERT(R.cols() >= 2 * (3 - n));
  RC_ASSERT((leg.J.transpose() * R).cwiseAbs().maxCoeff() < 1e-9);
  RC_ASSERT(Compute(leg, ActuationMethod::kChiacchio).status == ActuationStatus::kNotApplicable);
}

}  // namespace
}  // namespace actpoly
