// The structured sums on stances a hair away from HyQ's symmetric one, as a
// real robot's state is: feet moved, joint angles moved or rounded as an
// encoder reads them, cones tilted, per-leg torque limits and μ, feet nearly
// collinear or coincident, each by δ from 1e-12 to 1e-3. A sum the walk
// returns must pass the checks of DESIGN.md §5 against the vertex sums and
// answer CoM queries as the lifted LP does; a member the walk cannot settle
// must say so (kNumericalFailure with the step), never return a wrong set.

#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/feasibility.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

struct Member {
  std::string name;
  testing::NearSymmetry near;
};

std::string Name(const char* family, double size) {
  std::ostringstream name;
  name << family << "/" << size;
  return name.str();
}

std::vector<Member> Family() {
  std::vector<Member> members;
  for (const double delta : {1e-12, 1e-9, 1e-7, 1e-5, 1e-3}) {
    members.push_back({Name("foot_shift", delta), {.foot_shift = delta}});
    members.push_back({Name("joint_shift", delta), {.joint_shift = delta}});
    members.push_back({Name("normal_tilt", delta), {.normal_tilt = delta}});
    members.push_back({Name("torque_spread", delta), {.torque_spread = delta}});
    members.push_back({Name("mu_spread", delta), {.mu_spread = delta}});
    members.push_back({Name("collinear_gap", delta), {.collinear_gap = delta}});
    members.push_back({Name("coincident_gap", delta), {.coincident_gap = delta}});
  }
  for (int decimals = 2; decimals <= 6; ++decimals) {
    members.push_back({Name("joint_decimals", decimals), {.joint_decimals = decimals}});
  }
  members.push_back({"uniform_torque/100", {.uniform_torque = 100.0}});
  return members;
}

// Validity (every vertex sum satisfies every row) and completeness (the
// support functions agree in random directions) against the vertex sums.
// The checks' tightness test is left out: a near-symmetric sum has true
// vertices whose tight rows span all six directions only to 1e-8, which that
// test's rank tolerance counts as fewer.
::testing::AssertionResult IsValidAndComplete(const HPolytope& H, const VPolytope& sums) {
  const double scale = DataScale(sums.vertices());
  const double violation = ((H.A() * sums.vertices()).colwise() - H.b()).maxCoeff();
  if (violation > 1e-9 * scale) return ::testing::AssertionFailure() << "a vertex sum violates a row by " << violation;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd u(6);
    for (int i = 0; i < 6; ++i) u(i) = normal(rng);
    u.normalize();
    const SupportResult from_h = H.Support(u);
    const double from_v = (u.transpose() * sums.vertices()).maxCoeff();
    if (from_h.status != SupportStatus::kFinite || std::abs(from_h.value - from_v) > 1e-6 * scale) {
      return ::testing::AssertionFailure() << "support functions differ in direction " << u.transpose() << ": H gives "
                                           << from_h.value << ", the vertex sums " << from_v;
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(NearSymmetricStanceTest, StructuredFwpIsCorrectOrSaysItFailed) {
  const auto dd = MakeBackend("dd");
  int walked = 0;
  for (const Member& member : Family()) {
    SCOPED_TRACE(member.name);
    const Stance stance = testing::NearSymmetricHyQStance(member.near, 7, *dd);
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructuredStrict, *dd);
    if (fwp.status != ConversionStatus::kOk) {
      EXPECT_EQ(fwp.status, ConversionStatus::kNumericalFailure);
      EXPECT_FALSE(fwp.diagnostics.message.empty());
      continue;
    }
    ++walked;
    EXPECT_EQ(fwp.dimension(), 6);
    EXPECT_TRUE(IsValidAndComplete(*fwp.h_rep, testing::VertexSums(stance, &ContactSets::feasible)));
    LiftedLp lp(stance);
    for (double x = -0.3; x <= 0.3; x += 0.05) {
      const Wrench w = RequiredWrench(85.0, Eigen::Vector3d(x, 0.5 * x, 0.0), stance.p_WO());
      EXPECT_EQ(fwp.h_rep->Contains(w, 1e-9), lp.Contains(w).feasible) << "CoM x = " << x;
    }
  }
  RecordProperty("walked", walked);
  RecordProperty("members", static_cast<int>(Family().size()));
}

}  // namespace
}  // namespace actpoly
