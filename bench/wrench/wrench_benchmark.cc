// Wrench polytopes and feasibility queries, with the
// generic routes and GLPK as baselines in the same run.
//   build/bench/actpoly_bench
//   --benchmark_filter='BM_AWP|BM_FWP|BM_CWC|BM_Contains|BM_Margin|BM_FeasibleRegion|BM_Stance'
// Fixtures: `hyq` (HyQ, feet near (±0.3, ±0.2, −0.5) m, slightly uneven),
// `hyq_symmetric` (the demo's rectangular stance, many degenerate facets),
// `random` (a random quadruped), and `near_symmetric/<δ>` (the rectangular
// stance with each foot moved by up to δ m, seed 7: from 1e-9 to 1e-5 ties
// the walk cannot settle, so the FWP comes from the exact walk; at 1e-12
// the walk's tolerances take the stance for the rectangle, at 1e-3 it is
// generic) and
// `near_symmetric/encoder` (LF's joint angles rounded to three decimals).

#include <benchmark/benchmark.h>

#include <map>
#include <numbers>
#include <random>

#include "actpoly/geometry/containment_index.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/wrench/feasibility.h"
#include "actpoly/wrench/feasible_region.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/stance_optimiser.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "glpk_lp.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

constexpr double kHyQMass = 85.0;

const ConversionBackend& Dd() {
  static const auto dd = MakeBackend("dd");
  return *dd;
}

const Stance& Fixture(const std::string& name) {
  static const Stance hyq = testing::HyQStance(4, Dd());
  static const Stance random = testing::RandomQuadrupedStance(4, 20261214, Dd());
  static const Stance symmetric = testing::HyQSymmetricStance(Dd());
  static const std::map<std::string, Stance> near = [] {
    std::map<std::string, Stance> stances;
    for (const auto& [key, shift] :
         {std::pair{"1e-12", 1e-12}, {"1e-9", 1e-9}, {"1e-7", 1e-7}, {"1e-5", 1e-5}, {"1e-3", 1e-3}}) {
      stances.emplace(std::string("near_symmetric/") + key,
                      testing::NearSymmetricHyQStance({.foot_shift = shift}, 7, Dd()));
    }
    stances.emplace("near_symmetric/encoder", testing::NearSymmetricHyQStance({.joint_decimals = 3}, 7, Dd()));
    return stances;
  }();
  if (const auto it = near.find(name); it != near.end()) return it->second;
  return name == "hyq" ? hyq : name == "random" ? random : symmetric;
}

void Report(benchmark::State& state, const Conversion& result) {
  if (!result.succeeded()) {
    state.SkipWithError(result.diagnostics.message.c_str());
    return;
  }
  state.counters["facets"] = result.h_rep->num_inequalities();
  state.counters["dimension"] = result.dimension();
}

using SumFunction = Conversion (*)(const Stance&, SumMethod, const ConversionBackend&, bool, SumWorkspace*);

void BM_Sum(benchmark::State& state, SumFunction sum, SumMethod method, const std::string& backend,
            const std::string& fixture) {
  const Stance& stance = Fixture(fixture);
  const auto b = MakeBackend(backend);
  // As a controller computing stance after stance: one workspace, reused.
  SumWorkspace workspace;
  Conversion result;
  for (auto _ : state) {
    result = sum(stance, method, *b, false, &workspace);
    benchmark::DoNotOptimize(result);
  }
  Report(state, result);
}

void BM_AWP(benchmark::State& state, SumMethod method, const std::string& backend, const std::string& fixture) {
  BM_Sum(state, &ComputeAWP, method, backend, fixture);
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_AWP, zonotope/hyq, SumMethod::kZonotope, "dd", "hyq")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AWP, structured/hyq, SumMethod::kStructured, "dd", "hyq")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AWP, generic_qhull/hyq, SumMethod::kGeneric, "qhull", "hyq")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_AWP, zonotope/random, SumMethod::kZonotope, "dd", "random")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AWP, generic_qhull/random, SumMethod::kGeneric, "qhull", "random")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// clang-format on

void BM_FWP(benchmark::State& state, SumMethod method, const std::string& backend, const std::string& fixture) {
  BM_Sum(state, &ComputeFWP, method, backend, fixture);
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_FWP, structured/hyq, SumMethod::kStructured, "dd", "hyq")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FWP, generic_qhull/hyq, SumMethod::kGeneric, "qhull", "hyq")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_FWP, structured/hyq_symmetric, SumMethod::kStructured, "dd", "hyq_symmetric")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FWP, generic_qhull/hyq_symmetric, SumMethod::kGeneric, "qhull", "hyq_symmetric")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_FWP, structured/random, SumMethod::kStructured, "dd", "random")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FWP, structured/near_symmetric/1e-12, SumMethod::kStructured, "dd", "near_symmetric/1e-12")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FWP, structured/near_symmetric/1e-9, SumMethod::kStructured, "dd", "near_symmetric/1e-9")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FWP, structured/near_symmetric/1e-7, SumMethod::kStructured, "dd", "near_symmetric/1e-7")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FWP, structured/near_symmetric/1e-5, SumMethod::kStructured, "dd", "near_symmetric/1e-5")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FWP, structured/near_symmetric/1e-3, SumMethod::kStructured, "dd", "near_symmetric/1e-3")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FWP, structured/near_symmetric/encoder, SumMethod::kStructured, "dd", "near_symmetric/encoder")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FWP, generic_qhull/random, SumMethod::kGeneric, "qhull", "random")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// clang-format on

void BM_CWC(benchmark::State& state, const std::string& backend, const std::string& fixture) {
  const Stance& stance = Fixture(fixture);
  const auto b = MakeBackend(backend);
  Conversion result;
  for (auto _ : state) {
    result = ComputeCWC(stance, *b);
    benchmark::DoNotOptimize(result);
  }
  Report(state, result);
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_CWC, dd/hyq, "dd", "hyq");
BENCHMARK_CAPTURE(BM_CWC, cdd/hyq, "cdd", "hyq");
BENCHMARK_CAPTURE(BM_CWC, dd/random, "dd", "random");
// clang-format on

const HPolytope& Fwp() {
  static const HPolytope fwp = *ComputeFWP(Fixture("hyq"), SumMethod::kStructured, Dd()).h_rep;
  return fwp;
}

// Wrenches around the standing one: about half feasible.
Eigen::MatrixXd QueryWrenches(int n) {
  const Wrench standing = RequiredWrench(kHyQMass, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd W(6, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < 6; ++i) W(i, j) = standing[i] + (i < 3 ? 200.0 : 50.0) * normal(rng);
  }
  return W;
}

// H-rep membership: `plain` is HPolytope::Contains (every row), `indexed` a
// ContainmentIndex with the standing wrench as its reference point (one
// bound per cluster of rows, then the rows of the clusters it cannot clear).
const ContainmentIndex& FwpIndex() {
  static const ContainmentIndex index(Fwp(),
                                      RequiredWrench(kHyQMass, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
  return index;
}

void BM_ContainsHRep(benchmark::State& state, bool indexed) {
  const HPolytope& fwp = Fwp();
  const ContainmentIndex& index = FwpIndex();
  const Eigen::MatrixXd W = QueryWrenches(64);
  ContainmentWorkspace workspace;
  int j = 0, inside = 0;
  for (auto _ : state) {
    const bool in = indexed ? index.Contains(W.col(j), 1e-9, workspace) : fwp.Contains(W.col(j), 1e-9);
    inside += in;
    j = (j + 1) & 63;
  }
  state.counters["facets"] = fwp.num_inequalities();
  state.counters["inside_fraction"] = static_cast<double>(inside) / static_cast<double>(state.iterations());
  if (indexed) state.counters["clusters"] = index.num_clusters();
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_ContainsHRep, plain, false);
BENCHMARK_CAPTURE(BM_ContainsHRep, indexed, true);
// clang-format on

void BM_ContainsBatch(benchmark::State& state, bool indexed) {
  const HPolytope& fwp = Fwp();
  const ContainmentIndex& index = FwpIndex();
  const Eigen::MatrixXd W = QueryWrenches(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::vector<bool> inside = indexed ? index.ContainsBatch(W, 1e-9) : ContainsBatch(fwp, W, 1e-9);
    benchmark::DoNotOptimize(inside);
  }
  state.counters["wrenches_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * W.cols()), benchmark::Counter::kIsRate);
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_ContainsBatch, plain, false)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ContainsBatch, indexed, true)->Arg(1000)->Unit(benchmark::kMicrosecond);
// clang-format on

// A planner's stream: the CoM circling 5 cm about the centre while it
// accelerates (1 m/s² sideways, 0.3 m/s² up and down), 64 steps per lap.
Eigen::MatrixXd NearbyWrenches(int n) {
  Eigen::MatrixXd W(6, n);
  for (int j = 0; j < n; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / n;
    const Eigen::Vector3d com(0.05 * std::cos(angle), 0.05 * std::sin(angle), 0.0);
    const Eigen::Vector3d acceleration(std::cos(angle), std::sin(angle), 0.3 * std::sin(2.0 * angle));
    W.col(j) = RequiredWrench(kHyQMass, com, Eigen::Vector3d::Zero(), kDefaultGravity, acceleration);
  }
  return W;
}

// The lifted LP on a stream of wrenches (`random`: QueryWrenches; `nearby`:
// NearbyWrenches): `ours` keeps one LiftedLp (each solve warm-started from
// the last basis), `ours_cold` sets it up per query (ContainsLifted), `glpk`
// builds and solves GLPK's problem per query.
void BM_ContainsLP(benchmark::State& state, const std::string& solver, const std::string& stream) {
  const Stance& stance = Fixture("hyq");
  const LiftedSystem system = MakeLiftedSystem(stance);
  const Eigen::MatrixXd W = stream == "random" ? QueryWrenches(64) : NearbyWrenches(64);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.A.cols());
  LiftedLp lifted(stance);
  int j = 0, feasible = 0;
  double pivots = 0.0;
  for (auto _ : state) {
    const Wrench w = W.col(j);
    bool inside;
    if (solver == "ours") {
      inside = lifted.Contains(w).feasible;
      pivots += lifted.last_iterations();
    } else if (solver == "ours_cold") {
      inside = ContainsLifted(stance, w).feasible;
    } else {
      inside = testing::SolveWithGlpk(zero, system.A, system.b, system.G, w).status == LpStatus::kOptimal;
    }
    feasible += inside;
    j = (j + 1) & 63;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["feasible_fraction"] = static_cast<double>(feasible) / n;
  if (solver == "ours") state.counters["pivots"] = pivots / n;
  state.counters["rows"] = static_cast<double>(system.A.rows());
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_ContainsLP, ours/random, std::string("ours"), std::string("random"));
BENCHMARK_CAPTURE(BM_ContainsLP, ours_cold/random, std::string("ours_cold"), std::string("random"));
BENCHMARK_CAPTURE(BM_ContainsLP, glpk/random, std::string("glpk"), std::string("random"));
BENCHMARK_CAPTURE(BM_ContainsLP, ours/nearby, std::string("ours"), std::string("nearby"));
BENCHMARK_CAPTURE(BM_ContainsLP, ours_cold/nearby, std::string("ours_cold"), std::string("nearby"));
BENCHMARK_CAPTURE(BM_ContainsLP, glpk/nearby, std::string("glpk"), std::string("nearby"));
// clang-format on

void BM_Margin(benchmark::State& state) {
  const HPolytope& fwp = Fwp();
  const Eigen::MatrixXd W = QueryWrenches(64);
  int j = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Margin(fwp, W.col(j)));
    j = (j + 1) & 63;
  }
}
BENCHMARK(BM_Margin);

// The feasible region of the HyQ fixture from the stance: the preimage of
// the FWP's facets that the CoM plane crosses (found by walking them),
// the preimage of the whole FWP (its computation included), the projection.
void BM_FeasibleRegion(benchmark::State& state, const std::string& route) {
  const Stance& stance = Fixture("hyq");
  const RegionQuery query{kHyQMass, 0.0, kDefaultGravity};
  Region region;
  for (auto _ : state) {
    if (route == "preimage") {
      region = RegionByPreimage(stance, ContactLimits::kFrictionAndActuation, query, Dd());
    } else if (route == "preimage_whole") {
      const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, Dd());
      region = RegionByPreimage(*fwp.h_rep, stance.p_WO(), query, Dd());
    } else {
      region = RegionByProjection(stance, ContactLimits::kFrictionAndActuation, query);
    }
    benchmark::DoNotOptimize(region);
  }
  if (!region.message.empty()) state.SkipWithError(region.message.c_str());
  state.counters["vertices"] = static_cast<double>(region.vertices.cols());
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_FeasibleRegion, preimage, std::string("preimage"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FeasibleRegion, preimage_whole, std::string("preimage_whole"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FeasibleRegion, projection, std::string("projection"))->Unit(benchmark::kMillisecond);
// clang-format on

// The stance optimiser from the HyQ fixture's feet, the CoM 12 cm forward
// and 8 cm left of the base origin:
// each evaluation is one IK + FWP + margin, so BM_FWP/structured/hyq in the
// same run is its unit cost.
void BM_StanceOptimise(benchmark::State& state) {
  StandingRobot standing{MakeHyQ(HyQDefaultTorqueLimits()), {}, FrictionCone{}};
  const char* names[] = {"LF", "RF", "LH", "RH"};
  for (int i = 0; i < 4; ++i) standing.feet.push_back({names[i], testing::HyQFeet()[i]});
  standing.mass = kHyQMass;
  standing.p_WCoM = Eigen::Vector3d(0.12, 0.08, 0.0);
  StanceOptimum optimum;
  for (auto _ : state) {
    optimum = OptimiseStance(standing, Dd());
    benchmark::DoNotOptimize(optimum);
  }
  state.counters["evaluations"] = optimum.evaluations;
  state.counters["margin_gain_N"] = optimum.margin_gain();
  state.counters["s_per_evaluation"] =
      benchmark::Counter(static_cast<double>(optimum.evaluations) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StanceOptimise)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace actpoly
