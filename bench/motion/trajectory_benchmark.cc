// Motions checked sample by sample (CheckTrajectory), joint angles by IK or
// given, with the same per-sample LPs solved by GLPK in the same run as the
// baseline.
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
#include "bench_robots.h"
#include "glpk_lp.h"
#include "wrench_cases.h"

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
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * samples), benchmark::Counter::kIsRate);
}

// The motion with each foot's joint angles given, as a whole-body planner
// would give them (here IK's, from one check outside the timing).
std::vector<TrajectorySample> WithJointAngles(const Robot& robot, std::vector<TrajectorySample> samples,
                                              const TrajectoryOptions& options) {
  const TrajectoryVerdict verdict = CheckTrajectory(robot, samples, options);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    for (const Eigen::VectorXd& q : verdict.samples[k].q) samples[k].joint_positions.push_back(q);
  }
  return samples;
}

// `ours`: CheckTrajectory, joint angles by IK (`ik`) or given (`given_q`).
// `glpk`: per sample the contacts at the given joint angles, the same lifted
// system without conversions, and its feasibility LP by GLPK (statics only;
// no margin, binding limit or torques: less than ours computes).
void BM_Trajectory(benchmark::State& state, const std::string& robot, const std::string& angles,
                   const std::string& solver) {
  const Robot& model = bench::BenchRobot(robot);
  TrajectoryOptions options;
  options.mass = kMass;
  const std::vector<TrajectorySample> samples = angles == "ik" ? Bobbing() : WithJointAngles(model, Bobbing(), options);
  int feasible = 0;
  for (auto _ : state) {
    feasible = 0;
    if (solver == "ours") {
      const TrajectoryVerdict verdict = CheckTrajectory(model, samples, options);
      for (const SampleVerdict& s : verdict.samples) feasible += s.feasible;
      continue;
    }
    for (const TrajectorySample& s : samples) {
      std::vector<FootContact> feet;
      for (std::size_t i = 0; i < s.feet.size(); ++i) {
        feet.push_back(FootContact::AtJointAngles(s.feet[i].first, *s.joint_positions[i]));
      }
      LiftedSystem system;
      MakeLiftedSystem(Contacts(MakeRobotContacts(model, feet, options.friction, kDefaultGravity)),
                       Eigen::Vector3d::Zero(), system);
      const Wrench w = RequiredWrench(kMass, s.p_WCoM - s.p_WB, Eigen::Vector3d::Zero(), options.gravity);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.A.cols());
      feasible += testing::SolveWithGlpk(zero, system.A, system.b, system.G, w).status == LpStatus::kOptimal;
    }
  }
  state.counters["feasible"] = feasible;
  Count(state, samples.size());
}
// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_Trajectory, hyq/ik/ours, std::string("hyq"), std::string("ik"), std::string("ours"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trajectory, hyq/given_q/ours, std::string("hyq"), std::string("given_q"), std::string("ours"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trajectory, hyq/given_q/glpk, std::string("hyq"), std::string("given_q"), std::string("glpk"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trajectory, urdf_hyq/ik/ours, std::string("urdf"), std::string("ik"), std::string("ours"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trajectory, urdf_hyq/given_q/ours, std::string("urdf"), std::string("given_q"),
                  std::string("ours"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Trajectory, urdf_hyq/given_q/glpk, std::string("urdf"), std::string("given_q"),
                  std::string("glpk"))
    ->Unit(benchmark::kMillisecond);
// clang-format on

}  // namespace
}  // namespace actpoly
