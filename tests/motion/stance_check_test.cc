// CheckStance's per-contact numbers against a derivation that shares no code
// with it: each leg's largest normal force is the largest f_z over the
// vertices of F = P ∩ C, found here by solving every 3 × 3 system of its
// torque and pyramid rows (τ_min ≤ g − Jᵀf ≤ τ_max, |f_x|, |f_y| ≤ μ' f_z)
// and keeping the solutions that satisfy all of them.
#include "actpoly/motion/stance_check.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/hyq.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

// max f_z over {f : A f ≤ b} by its vertices (a bounded polytope of R³).
double LargestNormalForceByVertices(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b) {
  double best = -std::numeric_limits<double>::infinity();
  const Eigen::Index m = A.rows();
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = i + 1; j < m; ++j) {
      for (Eigen::Index k = j + 1; k < m; ++k) {
        Eigen::Matrix3d M;
        M << A.row(i), A.row(j), A.row(k);
        const Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
        if (lu.rank() < 3) continue;
        const Eigen::Vector3d f = lu.solve(Eigen::Vector3d(b[i], b[j], b[k]));
        const double scale = 1.0 + b.cwiseAbs().maxCoeff();
        if (((A * f - b).array() <= 1e-9 * scale).all()) best = std::max(best, f.z());
      }
    }
  }
  return best;
}

TEST(StanceCheckTest, EachLegsLargestNormalForceIsItsForceSetsHighestVertex) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const char* names[] = {"LF", "RF", "LH", "RH"};
  const std::vector<Eigen::Vector3d> nominal = testing::HyQFeet();
  const auto dd = MakeBackend("dd");
  for (const double mu : {0.3, 0.8}) {
    for (const double reach : {-0.04, 0.0, 0.02}) {
      std::vector<FootContact> feet;
      for (int i = 0; i < 4; ++i) feet.emplace_back(names[i], nominal[i] + Eigen::Vector3d(reach, -reach, reach));
      FrictionCone cone;
      cone.mu = mu;
      StanceCheckOptions options;
      options.mass = 85.0;
      options.max_normal_force = true;
      const Wrench w = RequiredWrench(85.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kDefaultGravity);
      const SampleVerdict verdict = CheckStance(hyq, feet, w, cone, Eigen::Matrix3d::Identity(), options, *dd);
      ASSERT_EQ(verdict.max_normal_force.size(), 4u) << verdict.reason;
      const double mu_face = mu * std::cos(std::numbers::pi / 4);  // the inner pyramid's faces
      for (int i = 0; i < 4; ++i) {
        const LegModel& leg = hyq.leg(names[i]);
        LegKinematics kin = leg.MakeKinematics();
        leg.Compute(verdict.q[i], kin);
        ASSERT_LT((kin.p_WF - feet[i].p_WF).norm(), 1e-9);
        Eigen::MatrixX3d A(10, 3);
        Eigen::VectorXd b(10);
        A.topRows(3) = -kin.J_WF.transpose();  // g − Jᵀf ≤ τ_max
        b.head(3) = leg.tau_max() - kin.g;
        A.middleRows(3, 3) = kin.J_WF.transpose();  // τ_min ≤ g − Jᵀf
        b.segment(3, 3) = kin.g - leg.tau_min();
        A.bottomRows(4) << 1, 0, -mu_face, -1, 0, -mu_face, 0, 1, -mu_face, 0, -1, -mu_face;
        b.tail(4).setZero();
        const double expected = LargestNormalForceByVertices(A, b);
        EXPECT_NEAR(verdict.max_normal_force[i], expected, 1e-7 * expected)
            << names[i] << ", mu " << mu << ", reach " << reach;
      }
    }
  }
}

}  // namespace
}  // namespace actpoly
