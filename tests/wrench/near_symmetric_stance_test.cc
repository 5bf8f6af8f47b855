// The structured sums on stances a hair away from HyQ's symmetric one, as a
// real robot's state is: feet moved, joint angles moved or rounded as an
// encoder reads them, cones tilted, per-leg torque limits and μ, feet nearly
// collinear or coincident, each by δ from 1e-12 to 1e-3. Every member's
// FWP comes from the structured route (the floating walk, or the exact
// walk where it meets a tie), is valid and complete against
// the vertex sums (docs/design.md §5) and answers CoM queries as the lifted LP
// does.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/feasibility.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "checks.h"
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

/** The structured FWP of `stance`: computed, valid and complete against the
 * vertex sums, and answering CoM queries as the lifted LP does. */
void ExpectStructuredAndCorrect(const Stance& stance, const ConversionBackend& backend, int& exact) {
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, backend);
  ASSERT_EQ(fwp.status, ConversionStatus::kOk) << fwp.diagnostics.message;
  EXPECT_EQ(fwp.diagnostics.backend, "structured");
  exact += fwp.diagnostics.message.find("facets walked exactly") != std::string::npos;
  EXPECT_EQ(fwp.dimension(), 6);
  EXPECT_TRUE(testing::IsValidAndSupported(*fwp.h_rep, testing::VertexSums(stance, &ContactSets::feasible), 11, 20));
  LiftedLp lp(stance);
  for (double x = -0.3; x <= 0.3; x += 0.05) {
    const Wrench w = RequiredWrench(85.0, Eigen::Vector3d(x, 0.5 * x, 0.0), stance.p_WO());
    EXPECT_EQ(fwp.h_rep->Contains(w, 1e-9), lp.Contains(w).feasible) << "CoM x = " << x;
  }
}

TEST(NearSymmetricStanceTest, StructuredFwpIsCorrect) {
  const auto dd = MakeBackend("dd");
  int exact = 0;
  for (const Member& member : Family()) {
    SCOPED_TRACE(member.name);
    ExpectStructuredAndCorrect(testing::NearSymmetricHyQStance(member.near, 7, *dd), *dd, exact);
  }
  // The floating walk settles the rest; these need the exact walk.
  EXPECT_GE(exact, 20);
  RecordProperty("exact", exact);
  RecordProperty("members", static_cast<int>(Family().size()));
}

// Random members between the named ones: a random departure, its size
// log-uniform in [1e-11, 1e-4], a random seed (the generator's own seed is
// fixed, so the draws are the same in every run).
TEST(NearSymmetricStanceTest, RandomMembersAreStructuredAndCorrect) {
  const auto dd = MakeBackend("dd");
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> exponent(-11.0, -4.0);
  int exact = 0;
  for (int draw = 0; draw < 6; ++draw) {
    const double size = std::pow(10.0, exponent(rng));
    testing::NearSymmetry near;
    const int family = static_cast<int>(rng() % 5);
    if (family == 0) near.foot_shift = size;
    if (family == 1) near.joint_shift = size;
    if (family == 2) near.normal_tilt = size;
    if (family == 3) near.mu_spread = size;
    if (family == 4) near.coincident_gap = size;
    const std::uint64_t seed = rng();
    SCOPED_TRACE(::testing::Message() << "family " << family << ", size " << size << ", seed " << seed);
    ExpectStructuredAndCorrect(testing::NearSymmetricHyQStance(near, seed, *dd), *dd, exact);
  }
  RecordProperty("exact", exact);
}

}  // namespace
}  // namespace actpoly
