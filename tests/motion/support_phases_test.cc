#include "actpoly/motion/support_phases.h"

#include <gtest/gtest.h>

#include "actpoly/legs/hyq.h"
#include "actpoly/scenario/trajectory_file.h"

namespace actpoly {
namespace {

std::string Example(const std::string& name) {
  return std::string(ACTPOLY_SOURCE_DIR) + "/examples/trajectories/" + name;
}

// Whether p is inside the convex polygon V (counter-clockwise), by `margin` m.
bool Inside(const Eigen::Matrix2Xd& V, const Eigen::Vector2d& p, double margin) {
  for (Eigen::Index c = 0; c < V.cols(); ++c) {
    const Eigen::Vector2d a = V.col(c), b = V.col((c + 1) % V.cols());
    const Eigen::Vector2d edge = (b - a).normalized();
    if (edge.x() * (p - a).y() - edge.y() * (p - a).x() < margin) return false;
  }
  return true;
}

// The crawl moves slowly (no acceleration): each sample is feasible exactly
// when its CoM is over the one support phase's static feasible region.
TEST(SupportPhasesTest, TheCrawlsCoMLeavesItsRegionWhenItFails) {
  const TrajectoryFile file = LoadTrajectory(Example("hyq_crawl_pushed_out.json"));
  const TrajectoryVerdict verdict = CheckTrajectory(*file.robot, file.samples, file.options);
  const std::vector<SupportPhase> phases = SupportPhases(*file.robot, file.samples, verdict, file.options);
  ASSERT_EQ(phases.size(), 1u);
  EXPECT_EQ(phases[0].first, 0u);
  EXPECT_EQ(phases[0].last, file.samples.size() - 1);
  EXPECT_EQ(phases[0].legs, (std::vector<std::string>{"LF", "RF", "LH"}));
  ASSERT_EQ(phases[0].feasible.status, Region::Status::kOk) << phases[0].feasible.message;
  for (std::size_t k = 0; k < file.samples.size(); ++k) {
    const Eigen::Vector2d com = file.samples[k].p_WCoM.head<2>();
    if (verdict.samples[k].feasible) {
      EXPECT_TRUE(Inside(phases[0].feasible.vertices, com, -1e-6)) << k;
    } else {
      EXPECT_FALSE(Inside(phases[0].feasible.vertices, com, 1e-6)) << k;
    }
  }
}

// The trot: a phase per diagonal and one per instant all four feet are
// down; a diagonal's static region is a segment on the line between its
// feet, put into the world where the base is at the phase's middle.
TEST(SupportPhasesTest, TheTrotsDiagonalsHaveSegmentsOnTheirLines) {
  const TrajectoryFile file = LoadTrajectory(Example("hyq_trot.json"));
  const TrajectoryVerdict verdict = CheckTrajectory(*file.robot, file.samples, file.options);
  const std::vector<SupportPhase> phases = SupportPhases(*file.robot, file.samples, verdict, file.options);
  ASSERT_EQ(phases.size(), 15u);
  int diagonals = 0;
  for (const SupportPhase& phase : phases) {
    ASSERT_EQ(phase.feasible.status, Region::Status::kOk) << phase.feasible.message;
    if (phase.legs.size() == 4) {
      EXPECT_EQ(phase.first, phase.last);
      EXPECT_GT(phase.feasible.area, 0.05);  // m²
      continue;
    }
    ++diagonals;
    ASSERT_EQ(phase.legs.size(), 2u);
    EXPECT_LT(phase.feasible.area, 1e-9);
    const Eigen::Vector2d a = phase.feet.col(0), u = (phase.feet.col(1) - a).normalized();
    for (Eigen::Index c = 0; c < phase.feasible.vertices.cols(); ++c) {
      const Eigen::Vector2d d = phase.feasible.vertices.col(c) - a;
      EXPECT_LT(std::abs(u.x() * d.y() - u.y() * d.x()), 1e-6);  // on the diagonal
    }
  }
  EXPECT_EQ(diagonals, 8);
  EXPECT_THROW(SupportPhases(*file.robot, std::vector<TrajectorySample>(file.samples.begin(), file.samples.end() - 1),
                             verdict, file.options),
               std::invalid_argument);
}

}  // namespace
}  // namespace actpoly
