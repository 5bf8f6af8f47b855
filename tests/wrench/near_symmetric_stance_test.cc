// The structured sums on stances a hair away from HyQ's symmetric one, as a
// real robot's state is: feet moved, joint angles moved or rounded as an
// encoder reads them, cones tilted, per-leg torque limits and μ, feet nearly
// collinear or coincident, each by δ from 1e-12 to 1e-3. Every member's
// FWP comes from the structured route (the walk, or the exact facet
// enumeration where the walk meets a tie), is valid and complete against
// the vertex sums (DESIGN.md §5) and answers CoM queries as the lifted LP
// does.

#include <gtest/gtest.h>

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

TEST(NearSymmetricStanceTest, StructuredFwpIsCorrect) {
  const auto dd = MakeBackend("dd");
  int enumerated = 0;
  for (const Member& member : Family()) {
    SCOPED_TRACE(member.name);
    const Stance stance = testing::NearSymmetricHyQStance(member.near, 7, *dd);
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd);
    EXPECT_EQ(fwp.status, ConversionStatus::kOk) << fwp.diagnostics.message;
    if (fwp.status != ConversionStatus::kOk) continue;
    EXPECT_EQ(fwp.diagnostics.backend, "structured");
    enumerated += fwp.diagnostics.message.find("facets enumerated exactly") != std::string::npos;
    EXPECT_EQ(fwp.dimension(), 6);
    EXPECT_TRUE(testing::IsValidAndSupported(*fwp.h_rep, testing::VertexSums(stance, &ContactSets::feasible), 11, 20));
    LiftedLp lp(stance);
    for (double x = -0.3; x <= 0.3; x += 0.05) {
      const Wrench w = RequiredWrench(85.0, Eigen::Vector3d(x, 0.5 * x, 0.0), stance.p_WO());
      EXPECT_EQ(fwp.h_rep->Contains(w, 1e-9), lp.Contains(w).feasible) << "CoM x = " << x;
    }
  }
  RecordProperty("enumerated", enumerated);
  RecordProperty("members", static_cast<int>(Family().size()));
}

}  // namespace
}  // namespace actpoly
