// LegModel::ComputeDynamics: h = M(q)q̈ + c(q, q̇) + g(q) of every shipped
// URDF leg against KDL's recursive Newton–Euler under the gravity a tilted
// base sees, the static case exactly g, and the models without inertias.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <random>

#include "actpoly/legs/callback_leg.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "leg_checks.h"
#include "urdf_chain.h"

namespace actpoly {
namespace {

Eigen::VectorXd Random(int n, double scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(-scale, scale);
  Eigen::VectorXd v(n);
  for (int j = 0; j < n; ++j) v[j] = uniform(rng);
  return v;
}

TEST(LegDynamicsTest, UrdfLegsMatchKdlsRecursiveNewtonEuler) {
  for (const auto& [file, base, feet] : std::vector<std::tuple<std::string, std::string,
                                                               std::vector<std::pair<std::string, std::string>>>>{
           {"hyq", "trunk", {{"LF", "lf_foot"}, {"RH", "rh_foot"}}},
           {"hyq_ankle", "trunk", {{"LF", "lf_foot"}}},
           {"solo12_like", "base_link", {{"FL", "FL_FOOT"}, {"HR", "HR_FOOT"}}}}) {
    const Robot robot =
        MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/" + file + ".urdf"), base, feet);
    std::mt19937 rng(3);
    for (const auto& model : robot.legs()) {
      const auto& leg = dynamic_cast<const UrdfLeg&>(*model);
      ASSERT_TRUE(leg.has_inertia()) << file;
      const UrdfLeg::Chain& chain = leg.chain();
      // Gravity as a base pitched by 0.4 rad and rolled by −0.25 rad sees it.
      const Eigen::Vector3d gravity =
          (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.25, Eigen::Vector3d::UnitX()))
              .toRotationMatrix()
              .transpose() *
          kDefaultGravity;
      KDL::ChainIdSolver_RNE rne(chain.kdl, KDL::Vector(gravity.x(), gravity.y(), gravity.z()));
      const int n = leg.num_joints();
      KDL::JntArray q(n), qd(n), qdd(n), torques(n);
      KDL::Wrenches no_contact(chain.kdl.getNrOfSegments(), KDL::Wrench::Zero());
      LegKinematics k = leg.MakeKinematics();
      for (int trial = 0; trial < 20; ++trial) {
        // Copied into KDL's own storage (a move would hand KDL's buffer to
        // this file's Eigen, which frees it differently under the sanitizers).
        const Eigen::VectorXd angles = testing::RandomConfiguration(leg, rng), speeds = Random(n, 10.0, rng),
                              accelerations = Random(n, 100.0, rng);  // rad, rad/s, rad/s²
        q.data = angles;
        qd.data = speeds;
        qdd.data = accelerations;
        ASSERT_GE(rne.CartToJnt(q, qd, qdd, no_contact, torques), 0);
        leg.ComputeDynamics(q.data, qd.data, qdd.data, gravity, k);
        const double scale = std::max(1.0, torques.data.cwiseAbs().maxCoeff());
        EXPECT_LT((k.h - torques.data).cwiseAbs().maxCoeff(), 1e-9 * scale) << file << " " << leg.name();
        // At rest the same call gives g exactly: the static analysis.
        leg.ComputeDynamics(q.data, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), gravity, k);
        EXPECT_EQ(k.h, k.g);
      }
    }
  }
}

TEST(LegDynamicsTest, ModelsWithoutInertiasKnowOnlyTheStaticCase) {
  const HyQLeg leg(HyQLegName::kLF, HyQDefaultTorqueLimits());
  EXPECT_FALSE(leg.has_inertia());
  LegKinematics k = leg.MakeKinematics();
  const Eigen::Vector3d q(0.0, 0.7, -1.4);
  leg.ComputeDynamics(q, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kDefaultGravity, k);
  EXPECT_EQ(k.h, k.g);
  try {
    leg.ComputeDynamics(q, Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::Zero(), kDefaultGravity, k);
    ADD_FAILURE() << "a moving massless leg accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no link inertias"), std::string::npos) << e.what();
  }
  EXPECT_THROW(leg.ComputeDynamics(q, Eigen::Vector2d::Zero(), Eigen::Vector3d::Zero(), kDefaultGravity, k), std::invalid_argument);
  EXPECT_THROW(leg.ComputeDynamics(q, Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::Zero(), kDefaultGravity, k), std::invalid_argument);
}

TEST(LegDynamicsTest, ACallbackLegAddsItsInertialTorquesToGravity) {
  // One joint moving a point mass m at length l: h = m l² q̈ + m g l cos q.
  const double m = 2.0, l = 0.5, gravity = 9.81;
  const CallbackLeg leg(
      "arm", [&](const Eigen::VectorXd& q) { return Eigen::Vector3d(l * std::cos(q[0]), 0, l * std::sin(q[0])); },
      [&](const Eigen::VectorXd& q) {
        Eigen::MatrixXd J(3, 1);
        J << -l * std::sin(q[0]), 0, l * std::cos(q[0]);
        return J;
      },
      Eigen::VectorXd::Constant(1, -3), Eigen::VectorXd::Constant(1, 3), Eigen::VectorXd::Constant(1, -50),
      Eigen::VectorXd::Constant(1, 50),
      [&](const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
        return Eigen::VectorXd::Constant(1, -m * g.z() * l * std::cos(q[0]));
      },
      [&](const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd& qdd) {
        return Eigen::VectorXd(m * l * l * qdd);
      });
  ASSERT_TRUE(leg.has_inertia());
  LegKinematics k = leg.MakeKinematics();
  leg.ComputeDynamics(Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Constant(1, 2.0),
                      Eigen::VectorXd::Constant(1, 4.0), kDefaultGravity, k);
  EXPECT_NEAR(k.h[0], m * l * l * 4.0 + m * gravity * l * std::cos(0.3), 1e-12);
}

}  // namespace
}  // namespace actpoly
