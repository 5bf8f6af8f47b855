// Batches of stances and motions: the same verdicts, bit for bit, whatever
// the thread count and chunk size; sampled stances keyed by their index;
// the margin a continuous function of the stance.
#include "actpoly/batch/stance_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "actpoly/batch/stance_sampler.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

constexpr double kMass = 85.0;

StanceDistribution HyQDistribution() {
  StanceDistribution d;
  const char* names[] = {"LF", "RF", "LH", "RH"};
  const std::vector<Eigen::Vector3d> feet = testing::HyQFeet();
  for (int i = 0; i < 4; ++i) d.nominal_feet.emplace_back(names[i], feet[i]);
  d.foot_box = Eigen::Vector3d(0.08, 0.06, 0.05);
  d.com_box = Eigen::Vector3d(0.3, 0.25, 0.0);
  d.roll = {-0.15, 0.15};
  d.pitch = {-0.15, 0.15};
  d.mu = {0.3, 1.0};
  d.torque_scale = {0.6, 1.0};
  d.seed = 7;
  return d;
}

StanceCheckOptions Options() {
  StanceCheckOptions options;
  options.mass = kMass;
  return options;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void ExpectSameVerdicts(const std::vector<SampleVerdict>& a, const std::vector<SampleVerdict>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].feasible, b[k].feasible) << k;
    EXPECT_TRUE(SameBits(a[k].margin, b[k].margin)) << k << ": " << a[k].margin << " vs " << b[k].margin;
    EXPECT_EQ(a[k].binding, b[k].binding) << k;
    EXPECT_EQ(a[k].reason, b[k].reason) << k;
    ASSERT_EQ(a[k].forces.size(), b[k].forces.size()) << k;
    for (std::size_t i = 0; i < a[k].forces.size(); ++i) EXPECT_TRUE(a[k].forces[i] == b[k].forces[i]) << k;
    EXPECT_EQ(a[k].max_normal_force, b[k].max_normal_force) << k;
  }
}

std::vector<StanceCase> Sampled(std::uint64_t first, std::uint64_t count) {
  std::vector<StanceCase> stances;
  for (std::uint64_t i = first; i < first + count; ++i) stances.push_back(SampleStance(HyQDistribution(), i));
  return stances;
}

TEST(StanceBatchTest, VerdictsAreTheSameBitsOnOneTwoAndSevenThreads) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const std::vector<StanceCase> stances = Sampled(0, 300);
  const std::vector<SampleVerdict> serial = LabelStances(hyq, stances, Options());
  int feasible = 0, unreachable = 0;
  for (const SampleVerdict& v : serial) {
    feasible += v.feasible;
    unreachable += v.max_normal_force.empty();
  }
  EXPECT_GT(feasible, 50);  // the distribution has both kinds
  EXPECT_LT(feasible, 290);
  EXPECT_LT(unreachable, 300);
  for (const int threads : {2, 7}) {
    for (const std::size_t chunk : {std::size_t{1}, std::size_t{13}, std::size_t{64}}) {
      BatchOptions batch;
      batch.threads = threads;
      batch.chunk = chunk;
      std::size_t calls = 0, last = 0;
      batch.progress = [&](std::size_t done, std::size_t total) {
        ++calls;
        EXPECT_GT(done, last);
        EXPECT_EQ(total, stances.size());
        last = done;
      };
      ExpectSameVerdicts(serial, LabelStances(hyq, stances, Options(), batch));
      EXPECT_EQ(last, stances.size());
      EXPECT_EQ(calls, (stances.size() + chunk - 1) / chunk);
    }
  }
}

// URDF legs are shared between the threads: their KDL chains must not be.
TEST(StanceBatchTest, UrdfLegsGiveTheSameBitsOnEveryThread) {
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}});
  const std::vector<StanceCase> stances = Sampled(0, 400);
  const std::vector<SampleVerdict> serial = LabelStances(urdf, stances, Options());
  for (const int threads : {2, 7}) {
    BatchOptions batch;
    batch.threads = threads;
    batch.chunk = 8;
    ExpectSameVerdicts(serial, LabelStances(urdf, stances, Options(), batch));
  }
}

TEST(StanceBatchTest, SampledStancesDependOnlyOnTheirIndexAndSeed) {
  const std::vector<StanceCase> all = Sampled(0, 40), tail = Sampled(25, 15);
  for (std::size_t k = 0; k < tail.size(); ++k) {
    EXPECT_TRUE(tail[k].p_WCoM == all[25 + k].p_WCoM);
    EXPECT_TRUE(tail[k].R_WB.coeffs() == all[25 + k].R_WB.coeffs());
    EXPECT_EQ(tail[k].mu, all[25 + k].mu);
    for (std::size_t l = 0; l < 4; ++l) EXPECT_TRUE(tail[k].feet[l].second == all[25 + k].feet[l].second);
  }
  StanceDistribution other = HyQDistribution();
  other.seed = 8;
  EXPECT_FALSE(SampleStance(other, 3).p_WCoM == all[3].p_WCoM);
  // Every number stays within its range.
  for (const StanceCase& s : all) {
    EXPECT_GE(s.mu, 0.3);
    EXPECT_LE(s.mu, 1.0);
    EXPECT_LE(std::abs(s.p_WCoM.x()), 0.3);
    EXPECT_EQ(s.p_WCoM.z(), 0.0);
  }
  double mean = 0.0;
  for (std::uint64_t i = 0; i < 10000; ++i) mean += CounterUniform(1, i, 0) / 10000.0;
  EXPECT_NEAR(mean, 0.5, 0.01);
}

// A real robot's state is near a tie: the margin must not jump when the
// base tilts by 1e-12 rad, or a limit turns redundant.
TEST(StanceBatchTest, TheMarginIsContinuousInTheStance) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<StanceCase> stances = Sampled(0, 200), tilted = stances;
  for (StanceCase& s : tilted) {
    s.R_WB = Eigen::Quaterniond(Eigen::AngleAxisd(1e-12, Eigen::Vector3d::UnitX())) * s.R_WB;
  }
  const std::vector<SampleVerdict> a = LabelStances(hyq, stances, Options()), b = LabelStances(hyq, tilted, Options());
  int compared = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!std::isfinite(a[k].margin)) continue;
    ++compared;
    EXPECT_NEAR(a[k].margin, b[k].margin, 1e-6) << k;
  }
  EXPECT_GT(compared, 60);
}

TEST(StanceBatchTest, BadStancesAndOptionsAreNamed) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<StanceCase> stances = Sampled(0, 3);
  stances[2].mu = -1.0;
  EXPECT_THROW(
      {
        try {
          (void)LabelStances(hyq, stances, Options());
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "stances[2]: mu = -1.000000 must be finite and positive");
          throw;
        }
      },
      std::invalid_argument);
  stances[2].mu = 0.5;
  stances[1].feet[0].first = "XX";
  EXPECT_THROW((void)LabelStances(hyq, stances, Options()), std::invalid_argument);
  BatchOptions none;
  none.threads = 0;
  EXPECT_THROW((void)LabelStances(hyq, Sampled(0, 3), Options(), none), std::invalid_argument);
  StanceDistribution inverted = HyQDistribution();
  inverted.mu = {1.0, 0.5};
  EXPECT_THROW((void)SampleStance(inverted, 0), std::invalid_argument);
}

TEST(StanceBatchTest, MotionsCheckedInParallelAreCheckedAsAlone) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<std::vector<TrajectorySample>> motions(5);
  for (std::size_t m = 0; m < motions.size(); ++m) {
    for (int k = 0; k < 12; ++k) {
      TrajectorySample s;
      s.t = 0.05 * k;
      s.p_WCoM = Eigen::Vector3d(0.03 * static_cast<double>(m) * std::sin(s.t * 6.0), 0.02 * k, 0.0);
      const StanceCase stance = SampleStance(HyQDistribution(), m);
      s.feet = stance.feet;
      motions[m].push_back(s);
    }
  }
  TrajectoryOptions options;
  options.mass = kMass;
  BatchOptions batch;
  batch.threads = 2;
  const std::vector<TrajectoryVerdict> parallel = CheckTrajectories(hyq, motions, options, batch);
  for (std::size_t m = 0; m < motions.size(); ++m) {
    const TrajectoryVerdict alone = CheckTrajectory(hyq, motions[m], options);
    ExpectSameVerdicts(alone.samples, parallel[m].samples);
    EXPECT_EQ(alone.first_infeasible, parallel[m].first_infeasible);
  }
}

}  // namespace
}  // namespace actpoly
