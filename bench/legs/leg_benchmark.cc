// Leg kinematics and per-leg actuation polytopes.
//   build/bench/actpoly_bench --benchmark_filter='BM_Leg|BM_Actuation'

#include <benchmark/benchmark.h>

#include <random>

#include "actpoly/legs/callback_leg.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "actpoly/wrench/actuation_polytope.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

// HyQ's left front leg: analytic, from the shipped URDF (KDL + NLopt), the
// 4-DOF variant of the URDF, or through callbacks.
std::shared_ptr<const LegModel> MakeLeg(const std::string& model) {
  if (model == "hyq") return std::make_shared<HyQLeg>(HyQLegName::kLF, HyQDefaultTorqueLimits());
  if (model.starts_with("urdf_")) {
    const std::string file = std::string(ACTPOLY_ROBOTS_DIR) + "/" + model.substr(5) + ".urdf";
    return std::make_shared<UrdfLeg>(UrdfDescription::FromFile(file), "LF", "trunk", "lf_foot");
  }
  auto leg = testing::HyQThroughCallbacks(HyQLegName::kLF);
  leg->set_ik_seed(Eigen::Vector3d(0.0, 0.8, -1.6));
  return leg;
}

void BM_LegJacobian(benchmark::State& state, const std::string& model) {
  const auto leg = MakeLeg(model);
  LegKinematics k = leg->MakeKinematics();
  Eigen::VectorXd q = Eigen::VectorXd::Constant(leg->num_joints(), 0.2);  // an ankle at 0.2 rad
  q.head<3>() << -0.1, 0.8, -1.6;
  for (auto _ : state) {
    leg->Compute(q, k);
    benchmark::DoNotOptimize(k.J_WF.data());
  }
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_LegJacobian, hyq, std::string("hyq"));
BENCHMARK_CAPTURE(BM_LegJacobian, callback, std::string("callback"));
BENCHMARK_CAPTURE(BM_LegJacobian, urdf_hyq, std::string("urdf_hyq"));
BENCHMARK_CAPTURE(BM_LegJacobian, urdf_hyq_ankle, std::string("urdf_hyq_ankle"));
// clang-format on

void BM_LegIK(benchmark::State& state, const std::string& model) {
  const auto leg = MakeLeg(model);
  const Eigen::Vector3d p(0.35, 0.25, -0.55);
  IkResult ik;
  for (auto _ : state) {
    ik = leg->InverseKinematics(p);
    benchmark::DoNotOptimize(ik.q.data());
  }
  state.counters["residual_m"] = ik.residual;
  if (!ik.ok()) state.SkipWithError(ik.message.c_str());
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_LegIK, hyq, std::string("hyq"));
BENCHMARK_CAPTURE(BM_LegIK, callback, std::string("callback"));
BENCHMARK_CAPTURE(BM_LegIK, urdf_hyq, std::string("urdf_hyq"));
BENCHMARK_CAPTURE(BM_LegIK, urdf_hyq_ankle, std::string("urdf_hyq_ankle"));
// clang-format on

// The target: HyQ's Jacobian and its vertex-mapping actuation
// polytope (the 8 vertices) for one leg, under 0.5 µs.
void BM_HyQJacobianAndVertexMapping(benchmark::State& state) {
  const HyQLeg leg(HyQLegName::kLF, HyQDefaultTorqueLimits());
  LegKinematics k = leg.MakeKinematics();
  const Eigen::Vector3d q(-0.1, 0.8, -1.6);
  for (auto _ : state) {
    leg.Compute(q, k);
    const Eigen::Matrix3Xd V =
        ActuationVertices(k.J_WF, k.g, leg.tau_min(), leg.tau_max(), ActuationMethod::kVertexMapping);
    benchmark::DoNotOptimize(V.data());
  }
}
BENCHMARK(BM_HyQJacobianAndVertexMapping);

struct RandomLeg {
  Eigen::MatrixXd J;
  Eigen::VectorXd g, tau_min, tau_max;
};

RandomLeg MakeRandomLeg(int n) {
  std::mt19937_64 rng(42 + n);
  std::uniform_real_distribution<double> entry(-0.4, 0.4), limit(40.0, 150.0);
  RandomLeg leg{Eigen::MatrixXd(3, n), Eigen::VectorXd::Zero(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < leg.J.size(); ++i) leg.J.data()[i] = entry(rng);
  for (int j = 0; j < n; ++j) leg.tau_max[j] = limit(rng), leg.tau_min[j] = -leg.tau_max[j];
  return leg;
}

// Both representations, through the dd backend, per method and joint count.
void BM_ActuationPolytope(benchmark::State& state, ActuationMethod method) {
  const int n = static_cast<int>(state.range(0));
  const RandomLeg leg = MakeRandomLeg(n);
  const auto dd = MakeBackend("dd");
  ActuationPolytope P;
  for (auto _ : state) {
    P = ComputeActuationPolytope(leg.J, leg.g, leg.tau_min, leg.tau_max, method, *dd);
    benchmark::DoNotOptimize(P);
  }
  if (P.status != ActuationStatus::kOk) {
    state.SkipWithError(P.message.c_str());
    return;
  }
  state.counters["vertices"] = P.polytope.v_rep->num_vertices();
  state.counters["facets"] = P.polytope.h_rep->num_inequalities();
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_ActuationPolytope, vertex_mapping, ActuationMethod::kVertexMapping)->Arg(3);
BENCHMARK_CAPTURE(BM_ActuationPolytope, pseudo_inverse, ActuationMethod::kPseudoInverse)->Arg(3)->Arg(4)->Arg(6);
BENCHMARK_CAPTURE(BM_ActuationPolytope, chiacchio, ActuationMethod::kChiacchio)->Arg(3)->Arg(4)->Arg(6);
BENCHMARK_CAPTURE(BM_ActuationPolytope, hrep, ActuationMethod::kHRep)->Arg(3)->Arg(4)->Arg(6);
// clang-format on

// Chiacchio's vertices alone (the 20 µs target for n = 6).
void BM_ChiacchioVertices(benchmark::State& state) {
  const RandomLeg leg = MakeRandomLeg(static_cast<int>(state.range(0)));
  Eigen::Matrix3Xd V;
  for (auto _ : state) {
    V = ActuationVertices(leg.J, leg.g, leg.tau_min, leg.tau_max, ActuationMethod::kChiacchio);
    benchmark::DoNotOptimize(V.data());
  }
  state.counters["vertices"] = static_cast<double>(V.cols());
}
BENCHMARK(BM_ChiacchioVertices)->Arg(3)->Arg(4)->Arg(6);

}  // namespace
}  // namespace actpoly
