// LimitNamer against the rows it names: every row of a friction pyramid's
// H-rep (FrictionCone::ToHPolytope, for 3 to 16 faces, tilted normals, with
// normal-force bounds) is its own face or bound, every ±J_j/‖J_j‖ its
// joint's torque limit, and the order of Limit lists torques, faces, bounds.
#include "actpoly/motion/limit_names.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "actpoly/legs/hyq.h"

namespace actpoly {
namespace {

TEST(LimitNamesTest, EveryRowOfThePyramidAndTheTorquesIsNamedAsItself) {
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, 3);
  J << 0.1, 0.3, -0.2, 0.0, 0.25, 0.1, -0.4, 0.05, 0.3;
  for (const int edges : {3, 4, 7, 16}) {
    for (const Eigen::Vector3d& normal : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.2, -0.4, 1.0)}) {
      FrictionCone cone;
      cone.edges = edges;
      cone.normal = normal;
      cone.mu = 0.6;
      cone.f_min = 5.0;
      cone.f_max = 400.0;
      const LimitNamer namer("RH", cone, J, {"haa", "hfe", "kfe"});
      const HPolytope rows = cone.ToHPolytope();
      ASSERT_EQ(rows.num_inequalities(), edges + 2);
      for (int k = 0; k < edges; ++k) {
        const Limit limit = namer.Identify(rows.A().row(k).transpose());
        EXPECT_EQ(limit.kind, Limit::Kind::kFrictionFace) << edges << " " << k;
        EXPECT_EQ(limit.index, k);
        EXPECT_EQ(limit.name, "RH friction face " + std::to_string(k));
      }
      EXPECT_EQ(namer.Identify(rows.A().row(edges).transpose()).name, "RH normal force at its minimum");
      EXPECT_EQ(namer.Identify(rows.A().row(edges + 1).transpose()).name, "RH normal force at its maximum");
      EXPECT_EQ(namer.Identify(Eigen::Vector3d(1, 1, 1).normalized()).name, "RH force limit");
    }
  }
  const LimitNamer namer("RH", FrictionCone{}, J, {"haa", "hfe", "kfe"});
  std::vector<Limit> limits;
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d u = J.col(j).normalized();
    const Limit at_max = namer.Identify(-u), at_min = namer.Identify(u);  // −J_jᵀ f ≤ τ_max − h bounds τ_j above
    EXPECT_EQ(at_max.name, "RH " + std::string(j == 0 ? "haa" : j == 1 ? "hfe" : "kfe") + " torque at its maximum");
    EXPECT_EQ(at_min.kind, Limit::Kind::kJointTorque);
    EXPECT_EQ(at_min.index, j);
    EXPECT_FALSE(at_min.upper);
    limits.push_back(at_max);
    limits.push_back(at_min);
  }
  limits.push_back(namer.Identify(FrictionCone{}.ToHPolytope().A().row(2).transpose()));
  std::sort(limits.begin(), limits.end());
  EXPECT_EQ(limits.front().name, "RH haa torque at its minimum");
  EXPECT_EQ(limits[1].name, "RH haa torque at its maximum");
  EXPECT_EQ(limits.back().name, "RH friction face 2");
  // Without names the joints are numbered.
  EXPECT_EQ(LimitNamer("LF", FrictionCone{}, J).Identify(J.col(1).normalized()).name,
            "LF joint 1 torque at its minimum");
}

}  // namespace
}  // namespace actpoly
