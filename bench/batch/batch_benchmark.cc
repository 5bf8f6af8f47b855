// Stances and motions in batches on 1 and 2 threads (LabelStances,
// CheckTrajectories): the 1-thread run is the serial baseline of the same run.
//   build/bench/actpoly_bench --benchmark_filter='Batch'
// Fixtures: the first 2000 stances of examples/datasets/hyq_stances.json
// (feet, CoM, roll, pitch, μ and torque limits varying; the lifted LP's
// label), with the analytic legs (`hyq`) or robots/hyq.urdf's (`urdf_hyq`,
// numerical IK); 16 bobbing motions of 200 samples, analytic legs.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "actpoly/batch/stance_batch.h"
#include "actpoly/batch/stance_sampler.h"
#include "actpoly/scenario/sample_spec.h"
#include "bench_robots.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

constexpr double kMass = 85.0;
const char* const kLegs[] = {"LF", "RF", "LH", "RH"};

// The first `count` stances of the example spec (the same as `actpoly
// sample examples/datasets/hyq_stances.json --count N`).
std::vector<StanceCase> Stances(std::size_t count) {
  const SampleSpec spec = LoadSampleSpec(std::string(ACTPOLY_SOURCE_DIR) + "/examples/datasets/hyq_stances.json");
  std::vector<StanceCase> stances;
  for (std::size_t i = 0; i < count; ++i) stances.push_back(SampleStance(spec.distribution, i));
  return stances;
}

void BM_StanceBatch(benchmark::State& state, const std::string& robot) {
  const std::vector<StanceCase> stances = Stances(2000);
  StanceCheckOptions options;
  options.mass = kMass;
  BatchOptions batch;
  batch.threads = static_cast<int>(state.range(0));
  std::size_t feasible = 0;
  for (auto _ : state) {
    const std::vector<SampleVerdict> verdicts = LabelStances(bench::BenchRobot(robot), stances, options, batch);
    feasible = 0;
    for (const SampleVerdict& v : verdicts) feasible += v.feasible;
    benchmark::DoNotOptimize(feasible);
  }
  state.counters["stances_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * stances.size()), benchmark::Counter::kIsRate);
  state.counters["feasible"] = static_cast<double>(feasible);
}

void BM_TrajectoryBatch(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> feet = testing::HyQFeet();
  std::vector<std::vector<TrajectorySample>> motions(16, std::vector<TrajectorySample>(200));
  for (std::size_t m = 0; m < motions.size(); ++m) {
    for (int k = 0; k < 200; ++k) {
      TrajectorySample& s = motions[m][k];
      s.t = 0.0025 * k;
      s.p_WB = Eigen::Vector3d(0, 0, 0.03 * std::sin(2.0 * std::numbers::pi * (1.0 + 0.1 * m) * s.t));
      s.p_WCoM = s.p_WB + Eigen::Vector3d(0.02, 0.01, 0.0);
      for (int i = 0; i < 4; ++i) s.feet.emplace_back(kLegs[i], feet[i]);
    }
  }
  TrajectoryOptions options;
  options.mass = kMass;
  BatchOptions batch;
  batch.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(CheckTrajectories(bench::BenchRobot("hyq"), motions, options, batch));
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * 16 * 200), benchmark::Counter::kIsRate);
}

// The second argument is the benchmark's name, as written: no formatter.
// clang-format off
BENCHMARK_CAPTURE(BM_StanceBatch, hyq, std::string("hyq"))
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StanceBatch, urdf_hyq, std::string("urdf_hyq"))
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
// clang-format on
BENCHMARK(BM_TrajectoryBatch)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace actpoly
