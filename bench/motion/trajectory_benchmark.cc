// Motions checked sample by sample (CheckTrajectory), with the same
// per-sample LPs solved by GLPK in the same run as the baseline.
//   build/bench/actpoly_bench --benchmark_filter='BM_Trajectory'
// Fixture: HyQ's base bobbing 3 cm at 2 Hz over its four fixed feet, 200
// samples at 400 Hz; `hyq` is the analytic (massless) model, `urdf_hyq`
// robots/hyq.urdf with its legs' dynamics.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "actpoly/backends/backend.h"
#include "actpoly/motion/trajectory.h"
#include "actpoly/wrench/lifted_lp.h"
#include "actpoly/wrench/robot_stance.h"
#include "glpk_lp.h"
#include "wrench_cases.h"
#include "bench_robots.h"

namespace actpoly {
namespace {

constexpr double kMass = 85.0;

std::vector<TrajectorySample> Bobbing() {
  const std::vector<Eigen::Vector3d> feet = testing::HyQFeet();
  const char* names[] = {"LF", "RF", "LH", "RH"};
  std::vector<TrajectorySample> samples(200);
  for (int k = 0; k < 200; ++k) {
    TrajectorySample& s = samples[k];
    s.t = 0.0025 * k;
    s.p_WB = Eigen::Vector3d(0, 0, 0.03 * std::sin(2.0 * std::numbers::pi * 2.0 * s.t));
    s.p_WCoM = s.p_WB + Eigen::Vector3d(0.02, 0.01, 0.0);
    for (int i = 0; i < 4; ++i) s.feet.emplace_back(names[i], feet[i]);
  }
  return samples;
}

void Count(benchmark::State& state, std::size_t samples) {
  state.counters["samples_per_s"] = benchmark::Counter(static_cast<double>(state.iterations() * samples),
                                                       benchmark::Counter::kIsRate);
}

// `ours`: CheckTrajectory. `glpk`: per sample the same IK, force sets and
// lifted system, the LP by GLPK instead (statics only: the baseline's LP).
void BM_Trajectory(benchmark::State& state, const std::string& robot, const std::string& solver) {
  const std::vector<TrajectorySample> samples = Bobbing();
  const Robot& model = bench::BenchRobot(robot);
  TrajectoryOptions options;
  options.mass = kMass;
  const auto dd = MakeBackend("dd");
  int feasible = 0;
  for (auto _ : state) {
    if (solver == "ours") {
      const TrajectoryVerdict verdict = CheckTrajectory(model, samples, options);
      feasible = 0;
      for (const SampleVerdict& s : verdict.samples) feasible += s.feasible;
      continue;
    }
    feasible = 0;
    for (const TrajectorySample& s : samples) {
      std::vector<FootContact> feet;
      for (const auto& [leg, p] : s.feet) feet.emplace_back(leg, p - s.p_WB);
      const Stance stance(Contacts(MakeRobotContacts(model, feet, options.friction, true)), Eigen::Vector3d::Zero(),
                          *dd);
      const LiftedSystem system = MakeLiftedSystem(stance);
      const Wrench w = RequiredWrench(kMass, s.p_WCoM - s.p_WB, Eigen::Vector3d::Zero(), options.gravity);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.A.cols());
      feasible += testing::SolveWithGlpk(zero, system.A, system.b, system.G, w).status == LpStatus::kOptimal;
    }
  }
  state.counters["feasible"] = feasible;
  Count(state, samples.size());
}
BENCHMARK_CAPTURE(BM_Trajectory, hyq/ik/ours, std::string("hyq"), std::string("ours"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trajectory, hyq/ik/glpk, std::string("hyq"), std::string("glpk"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trajectory, urdf_hyq/ik/ours, std::string("urdf"), std::string("ours"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trajectory, urdf_hyq/ik/glpk, std::string("urdf"), std::string("glpk"))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace actpoly
