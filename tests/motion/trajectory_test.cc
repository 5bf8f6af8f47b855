#include "actpoly/motion/trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "actpoly/backends/backend.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"
#include "actpoly/wrench/lifted_lp.h"
#include "actpoly/wrench/margin.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/wrench_polytopes.h"
#include "wrench_cases.h"

namespace actpoly {
namespace {

constexpr double kMass = 85.0;

std::string ToString(const Eigen::RowVector3d& v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::vector<std::pair<std::string, Eigen::Vector3d>> Feet(int count) {
  const std::vector<Eigen::Vector3d> feet = testing::HyQFeet();
  const char* names[] = {"LF", "RF", "LH", "RH"};
  std::vector<std::pair<std::string, Eigen::Vector3d>> out;
  for (int i = 0; i < count; ++i) out.emplace_back(names[i], feet[i]);
  return out;
}

TrajectoryOptions Options() {
  TrajectoryOptions options;
  options.mass = kMass;
  return options;
}

// The base, and the CoM with it, bobbing 3 cm up and down at `hertz` over
// HyQ's four fixed feet: `count` + 1 samples `step` s apart. The feet's
// velocity in the base frame is −ż = −A ω cos ωt along z.
constexpr double kBobAmplitude = 0.03;  // m
std::vector<TrajectorySample> Bobbing(double hertz, int count, double step) {
  const double omega = 2.0 * std::numbers::pi * hertz;
  std::vector<TrajectorySample> samples(static_cast<std::size_t>(count + 1));
  for (int k = 0; k <= count; ++k) {
    samples[k].t = step * k;
    samples[k].p_WB = Eigen::Vector3d(0, 0, kBobAmplitude * std::sin(omega * samples[k].t));
    samples[k].p_WCoM = samples[k].p_WB;
    samples[k].feet = Feet(4);
  }
  return samples;
}

// Nothing moves: each sample is the stance analysis' lifted LP — the first
// to the bit (the same system, built without conversions, and a cold
// start), the others within rounding (each starts from the last basis).
TEST(TrajectoryTest, AStaticMotionGivesTheStancesAnswerAtEverySample) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<TrajectorySample> samples(5);
  for (int k = 0; k < 5; ++k) {
    samples[k].t = 0.1 * k;
    samples[k].p_WCoM = Eigen::Vector3d(0.02, -0.01, 0.0);
    samples[k].feet = Feet(4);
  }
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, samples, Options());
  std::vector<FootContact> feet;
  for (const auto& [leg, p] : Feet(4)) feet.emplace_back(leg, p);
  const Stance stance(Contacts(MakeRobotContacts(hyq, feet, FrictionCone{}, kDefaultGravity)), Eigen::Vector3d::Zero(),
                      *MakeBackend("dd"));
  LiftedLp lp(stance, 1e9);
  const LiftedContainment expected =
      lp.Contains(RequiredWrench(kMass, samples[0].p_WCoM, Eigen::Vector3d::Zero(), kDefaultGravity));
  ASSERT_EQ(verdict.samples.size(), 5u);
  EXPECT_EQ(verdict.samples[0].margin, expected.slack);
  for (const SampleVerdict& s : verdict.samples) {
    EXPECT_TRUE(s.feasible);
    EXPECT_NEAR(s.margin, expected.slack, 1e-9 * expected.slack);
    EXPECT_FALSE(s.binding.empty());
    ASSERT_EQ(s.torques.size(), 4u);
    for (const Eigen::VectorXd& qd : s.qd) EXPECT_TRUE(qd.isZero(0.0));
  }
  EXPECT_FALSE(verdict.first_infeasible);
  EXPECT_NEAR(verdict.min_margin, expected.slack, 1e-9 * expected.slack);
  EXPECT_TRUE(verdict.infeasible_intervals.empty());
}

// The exact margins: the FWP's Margin of each sample's wrench, the FWP summed
// once while the feet stay and again when one foot moves.
TEST(TrajectoryTest, ExactMarginsReuseTheFwpWhileTheStanceStays) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<TrajectorySample> samples(6);
  for (int k = 0; k < 6; ++k) {
    samples[k].t = 0.1 * k;
    samples[k].p_WCoM = Eigen::Vector3d(0.01 * k, -0.01, 0.0);
    samples[k].feet = Feet(4);
    if (k >= 4) samples[k].feet[0].second.x() += 0.02;  // LF steps forward for the last two
  }
  TrajectoryOptions options = Options();
  options.exact_margin = true;
  options.leg_dynamics = false;
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, samples, options);
  EXPECT_EQ(verdict.fwp_computations, 2);
  for (int k : {0, 5}) {
    std::vector<FootContact> feet;
    for (const auto& [leg, p] : samples[k].feet) feet.emplace_back(leg, p);
    const std::unique_ptr<ConversionBackend> dd = MakeBackend("dd");
    const Stance stance(Contacts(MakeRobotContacts(hyq, feet, FrictionCone{}, kDefaultGravity)),
                        Eigen::Vector3d::Zero(), *dd);
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd);
    ASSERT_TRUE(fwp.h_rep);
    const double expected =
        Margin(*fwp.h_rep, RequiredWrench(kMass, samples[k].p_WCoM, Eigen::Vector3d::Zero(), kDefaultGravity)).margin;
    ASSERT_TRUE(verdict.samples[k].exact_margin);
    EXPECT_NEAR(*verdict.samples[k].exact_margin, expected, 1e-9) << k;
  }
  EXPECT_FALSE(CheckTrajectory(hyq, samples, Options()).samples[0].exact_margin);
}

// Three feet, the CoM pushed from inside their triangle to beyond its edge:
// feasible first, then infeasible from the first sample past the RF–LH edge
// on (derived here from the feet: the torques do not bind first), with the
// limits named: LF, the foot across that edge, would have to pull.
TEST(TrajectoryTest, ACrawlPushedOutOfItsSupportSaysWhenAndWhyItFails) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<TrajectorySample> samples(21);
  for (int k = 0; k <= 20; ++k) {
    samples[k].t = 0.05 * k;
    // From (0.1, 0.1) (inside LF, RF, LH) to (−0.2, −0.2) (beyond the RF–LH edge).
    samples[k].p_WCoM = Eigen::Vector3d(0.1 - 0.015 * k, 0.1 - 0.015 * k, 0.0);
    samples[k].feet = Feet(3);
  }
  // Where the diagonal x = y crosses the line from RF to LH (in x, y).
  const Eigen::Vector2d rf = testing::HyQFeet()[1].head<2>(), lh = testing::HyQFeet()[2].head<2>();
  const Eigen::Vector2d d = lh - rf;
  const double along = (rf.y() - rf.x()) / (d.x() - d.y());
  const double crossing = rf.x() + along * d.x();  // x = y there
  int first_outside = 0;
  while (0.1 - 0.015 * first_outside >= crossing) ++first_outside;
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, samples, Options());
  EXPECT_TRUE(verdict.samples.front().feasible);
  EXPECT_FALSE(verdict.samples.back().feasible);
  ASSERT_TRUE(verdict.first_infeasible);
  EXPECT_EQ(*verdict.first_infeasible, samples[first_outside].t);
  ASSERT_EQ(verdict.infeasible_intervals.size(), 1u);  // once out, it stays out
  EXPECT_EQ(verdict.infeasible_intervals[0].second, 1.0);
  EXPECT_GE(verdict.min_margin_time, *verdict.first_infeasible);
  // Just past the support some forces within the actuation polytopes' boxes
  // still make the wrench: the first infeasible sample has a margin, by how
  // much its worst limits must give, and names them: LF pulling first.
  const SampleVerdict& first = verdict.samples[first_outside];
  EXPECT_LT(first.margin, 0.0);
  EXPECT_TRUE(std::isfinite(first.margin));
  EXPECT_EQ(first.binding.rfind("LF would have to pull (f_n = -", 0), 0u) << first.binding;
  EXPECT_EQ(verdict.first_reason, first.reason);
  EXPECT_EQ(first.reason.rfind("LF would have to pull (f_n = -", 0), 0u) << first.reason;
  for (size_t k = 1; k < verdict.samples.size(); ++k) {
    EXPECT_LE(verdict.samples[k].margin, verdict.samples[k - 1].margin + 1e-6);  // it only gets worse
  }
}

// The reported forces and torques against the stance's own equations,
// recomputed from the leg models: the forces make the required wrench in
// the base frame (Σ f = m Rᵀ(a − g⃗), Σ p_F × f = c × Σ f about the base
// origin), each leg's torques are g(q) − Jᵀf at the reported angles with
// g under the world's gravity as the base sees it (Rᵀg⃗), and at a feasible
// sample every torque is within its limits and every force within the
// inner pyramid. The URDF HyQ (its legs have masses: g(q) ≠ 0), the CoM
// accelerating, on a level base, on a base pitched by −0.3 rad, and under
// Mars' gravity.
TEST(TrajectoryTest, TheReportedForcesAndTorquesSatisfyTheStanceEquations) {
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}});
  const Eigen::Matrix3d pitched = Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const std::vector<std::pair<Eigen::Matrix3d, Eigen::Vector3d>> cases = {
      {Eigen::Matrix3d::Identity(), kDefaultGravity},
      {pitched, kDefaultGravity},
      {Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, -3.71)}};
  for (const auto& [R, gravity] : cases) {
    std::vector<TrajectorySample> samples(9);
    for (int k = 0; k < 9; ++k) {
      samples[k].t = 0.1 * k;
      samples[k].R_WB = Eigen::Quaterniond(R);
      samples[k].p_WCoM = R * Eigen::Vector3d(-0.08 + 0.02 * k, 0.01 * (k - 4), 0.0);
      samples[k].a_WCoM = Eigen::Vector3d(0.5 * (k - 4), -0.3, 0.2 * k);
      for (const auto& [leg, p_BF] : Feet(4)) samples[k].feet.emplace_back(leg, R * p_BF);
    }
    TrajectoryOptions options = Options();
    options.gravity = gravity;
    options.friction.normal = R * Eigen::Vector3d::UnitZ();  // the ground under the feet
    const TrajectoryVerdict verdict = CheckTrajectory(urdf, samples, options);
    const double mu_face = options.friction.mu * std::cos(std::numbers::pi / 4);
    const Eigen::Vector3d gravity_B = R.transpose() * gravity;
    const std::string label = "gravity in the base frame " + ToString(gravity_B.transpose());
    int feasible = 0;
    for (int k = 0; k < 9; ++k) {
      const SampleVerdict& s = verdict.samples[k];
      if (s.forces.empty()) {  // no forces within the boxes make the wrench
        EXPECT_EQ(s.margin, -std::numeric_limits<double>::infinity()) << label << " " << k;
        continue;
      }
      ASSERT_EQ(s.forces.size(), 4u) << k;
      ASSERT_EQ(s.torques.size(), 4u) << k;
      const Eigen::Vector3d weight = kMass * R.transpose() * (*samples[k].a_WCoM - gravity);
      Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
      for (int i = 0; i < 4; ++i) {
        const LegModel& leg = urdf.leg(samples[k].feet[i].first);
        const Eigen::Vector3d p_BF = R.transpose() * samples[k].feet[i].second;
        LegKinematics kin = leg.MakeKinematics(), upright = leg.MakeKinematics();
        leg.Compute(s.q[i], kin, gravity_B);
        leg.Compute(s.q[i], upright, gravity);
        EXPECT_LT((kin.p_WF - p_BF).norm(), 1e-5) << label << " " << k << " " << leg.name();
        EXPECT_GT(kin.g.norm(), 0.3) << leg.name();  // N·m: the leg's own weight counts
        if (R != Eigen::Matrix3d::Identity()) {
          EXPECT_GT((kin.g - upright.g).norm(), 0.5) << leg.name();  // and the base's tilt does
        }
        const Eigen::VectorXd tau = kin.g - kin.J_WF.transpose() * s.forces[i];
        EXPECT_LT((s.torques[i] - tau).norm(), 1e-9 * std::max(1.0, tau.norm()))
            << label << " " << k << " " << leg.name();
        force += s.forces[i];
        moment += p_BF.cross(s.forces[i]);
        if (!s.feasible) continue;
        EXPECT_TRUE((tau.array() >= leg.tau_min().array() - 1e-6).all()) << label << " " << k << " " << leg.name();
        EXPECT_TRUE((tau.array() <= leg.tau_max().array() + 1e-6).all()) << label << " " << k << " " << leg.name();
        const Eigen::Vector3d& f = s.forces[i];
        EXPECT_LE(std::abs(f.x()), mu_face * f.z() + 1e-6) << label << " " << k << " " << leg.name();
        EXPECT_LE(std::abs(f.y()), mu_face * f.z() + 1e-6) << label << " " << k << " " << leg.name();
      }
      feasible += s.feasible ? 1 : 0;
      EXPECT_LT((force - weight).norm(), 1e-6 * weight.norm()) << label << " " << k;
      const Eigen::Vector3d c_B = R.transpose() * samples[k].p_WCoM;
      EXPECT_LT((moment - c_B.cross(weight)).norm(), 1e-6 * weight.norm()) << label << " " << k;
    }
    EXPECT_GE(feasible, 5) << label;  // most of them stand: the limits above were checked
  }
}

// A CoM on a parabola, c(t) = c₀ + v t + ½ a t², with its acceleration
// left to the finite differences: every sample, the first and the last
// included, gets the margins of the same motion with a given, as the
// second difference of three samples of a parabola is exact.
TEST(TrajectoryTest, TheFiniteDifferenceAccelerationIsTheMotionsAtEverySample) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const Eigen::Vector3d c0(-0.05, 0.02, 0.0), v(0.1, -0.05, 0.0), a(1.5, -0.8, 0.6);
  std::vector<TrajectorySample> differenced(11);
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.02 * k * (1.0 + 0.1 * k);  // uneven steps
    differenced[k].t = t;
    differenced[k].p_WCoM = c0 + v * t + 0.5 * a * t * t;
    differenced[k].feet = Feet(4);
  }
  std::vector<TrajectorySample> given = differenced;
  for (TrajectorySample& s : given) s.a_WCoM = a;
  const TrajectoryVerdict by_differences = CheckTrajectory(hyq, differenced, Options());
  const TrajectoryVerdict by_file = CheckTrajectory(hyq, given, Options());
  for (int k = 0; k <= 10; ++k) {
    EXPECT_NEAR(by_differences.samples[k].margin, by_file.samples[k].margin, 1e-6) << k;
  }
  // Accelerating, the margins differ from standing still at the same CoM.
  std::vector<TrajectorySample> still = given;
  for (TrajectorySample& s : still) s.a_WCoM = Eigen::Vector3d::Zero();
  EXPECT_GT(std::abs(CheckTrajectory(hyq, still, Options()).samples[0].margin - by_file.samples[0].margin), 1.0);
}

// The analytic HyQ has no inertias, so its legs' dynamics do not count, but
// its joints still turn as the base bobs: the speeds reported are the ones
// the speed limits were checked at, J⁻¹ of the foot's velocity in the base
// frame (within the finite differences' error), not zero.
TEST(TrajectoryTest, JointSpeedsAreReportedWhereTheLegsDynamicsDoNotCount) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const double amplitude = kBobAmplitude, omega = 2.0 * std::numbers::pi * 2.0;
  const std::vector<TrajectorySample> samples = Bobbing(2.0, 200, 0.0025);
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, samples, Options());
  double fastest = 0.0;
  for (int k = 1; k < 200; ++k) {
    const Eigen::Vector3d v_foot_in_base(0, 0, -amplitude * omega * std::cos(omega * samples[k].t));
    for (int i = 0; i < 4; ++i) {
      const LegModel& leg = hyq.leg(samples[k].feet[i].first);
      LegKinematics kin = leg.MakeKinematics();
      leg.Compute(verdict.samples[k].q[i], kin);
      const Eigen::Vector3d qd = kin.J_WF.fullPivLu().solve(v_foot_in_base);
      ASSERT_EQ(verdict.samples[k].qd.size(), 4u);
      EXPECT_LT((verdict.samples[k].qd[i] - qd).norm(), 1e-3 * std::max(1.0, qd.norm())) << k << " " << leg.name();
      fastest = std::max(fastest, qd.norm());
    }
  }
  EXPECT_GT(fastest, 0.3);  // rad/s: the joints do turn
}

// A motion whose middle sample no forces can hold: the least margin is the
// least finite one, and the sample without one is counted.
TEST(TrajectoryTest, TheLeastMarginIsTheLeastFiniteOneAndSamplesWithoutAreCounted) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<TrajectorySample> samples(3);
  for (int k = 0; k < 3; ++k) {
    samples[k].t = 0.1 * k;
    samples[k].p_WCoM = Eigen::Vector3d(0.01 * k, 0.0, 0.0);
    samples[k].a_WCoM = Eigen::Vector3d::Zero();
    samples[k].feet = Feet(4);
  }
  samples[1].a_WCoM = Eigen::Vector3d(0, 0, 400.0);  // 40 g upwards: beyond every box
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, samples, Options());
  ASSERT_EQ(verdict.samples[1].margin, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(verdict.samples_without_margin, 1);
  EXPECT_TRUE(std::isfinite(verdict.min_margin));
  EXPECT_EQ(verdict.min_margin, std::min(verdict.samples[0].margin, verdict.samples[2].margin));
  EXPECT_EQ(verdict.min_margin_time, verdict.samples[0].margin < verdict.samples[2].margin ? 0.0 : 0.2);
}

// A flight phase — no foot down — is feasible exactly when the CoM falls
// freely with its angular momentum constant, within kFlightTolerance of the
// weight (for HyQ, 0.0098 m/s² of g⃗): its margin is then +∞ and the motion's
// least margin and count skip it; otherwise it is infeasible and says what
// the motion would need from the ground.
TEST(TrajectoryTest, AFlightPhaseIsFeasibleExactlyWhenTheComFallsFreely) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const auto motion = [&](const Eigen::Vector3d& a_flight, const Eigen::Vector3d& momentum_rate) {
    std::vector<TrajectorySample> samples(3);
    for (int k = 0; k < 3; ++k) {
      samples[k].t = 0.1 * k;
      samples[k].a_WCoM = Eigen::Vector3d::Zero();
      if (k != 1) samples[k].feet = Feet(4);
    }
    samples[1].a_WCoM = a_flight;
    samples[1].angular_momentum_rate = momentum_rate;
    return CheckTrajectory(hyq, samples, Options());
  };
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  const TrajectoryVerdict falling = motion(kDefaultGravity, none);
  EXPECT_TRUE(falling.samples[1].feasible);
  EXPECT_EQ(falling.samples[1].margin, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(falling.samples[1].contacts.empty());
  EXPECT_FALSE(falling.first_infeasible);
  EXPECT_EQ(falling.samples_without_margin, 1);
  EXPECT_EQ(falling.min_margin, std::min(falling.samples[0].margin, falling.samples[2].margin));
  // Within the tolerance, and just beyond it, in the force and the moment.
  EXPECT_TRUE(motion(kDefaultGravity + Eigen::Vector3d(0.005, 0, 0), none).samples[1].feasible);
  EXPECT_FALSE(motion(kDefaultGravity + Eigen::Vector3d(0.02, 0, 0), none).samples[1].feasible);
  EXPECT_TRUE(motion(kDefaultGravity, Eigen::Vector3d(0, 0.5, 0)).samples[1].feasible);
  EXPECT_FALSE(motion(kDefaultGravity, Eigen::Vector3d(0, 2.0, 0)).samples[1].feasible);
  // Hovering: 85 kg × 9.81 m/s² = 833.85 N the ground is not there to give.
  const TrajectoryVerdict hovering = motion(none, none);
  EXPECT_FALSE(hovering.samples[1].feasible);
  EXPECT_EQ(hovering.samples[1].margin, -std::numeric_limits<double>::infinity());
  ASSERT_TRUE(hovering.first_infeasible);
  EXPECT_EQ(*hovering.first_infeasible, 0.1);
  EXPECT_NE(hovering.first_reason.find("a flight phase"), std::string::npos) << hovering.first_reason;
  EXPECT_NE(hovering.first_reason.find("833.9 N"), std::string::npos) << hovering.first_reason;
}

// The base bobs up and down over fixed feet: the joint speeds by finite
// differences match J⁻¹ of the foot's velocity in the base frame, and with
// the URDF legs' inertias the margins move with the motion.
TEST(TrajectoryTest, FiniteDifferenceSpeedsMatchTheBasesMotionAndDynamicsCount) {
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}});
  const double amplitude = kBobAmplitude, omega = 2.0 * std::numbers::pi * 2.0;  // 3 cm at 2 Hz
  std::vector<TrajectorySample> samples = Bobbing(2.0, 200, 0.0025);
  const TrajectoryVerdict moving = CheckTrajectory(urdf, samples, Options());
  TrajectoryOptions still = Options();
  still.leg_dynamics = false;
  const TrajectoryVerdict quasi_static = CheckTrajectory(urdf, samples, still);
  double largest_difference = 0.0;
  for (int k = 1; k < 200; ++k) {
    const double t = samples[k].t;
    const Eigen::Vector3d v_foot_in_base(0, 0, -amplitude * omega * std::cos(omega * t));
    const LegModel& leg = urdf.leg("LF");
    LegKinematics kin = leg.MakeKinematics();
    leg.Compute(moving.samples[k].q[0], kin);
    const Eigen::Vector3d qd = kin.J_WF.leftCols<3>().fullPivLu().solve(v_foot_in_base);
    EXPECT_LT((moving.samples[k].qd[0] - qd).norm(), 1e-3 * std::max(1.0, qd.norm())) << t;
    EXPECT_TRUE(moving.samples[k].feasible);
    largest_difference =
        std::max(largest_difference, std::abs(moving.samples[k].margin - quasi_static.samples[k].margin));
  }
  EXPECT_GT(largest_difference, 0.1);  // N: the legs' own inertia shows
  // The base's twist given instead: the speeds are J⁻¹v exactly, and the
  // margins those of the finite differences within their O(h²) error.
  for (int k = 0; k <= 200; ++k) {
    samples[k].v_WB = Eigen::Vector3d(0, 0, amplitude * omega * std::cos(omega * samples[k].t));
  }
  const TrajectoryVerdict twisted = CheckTrajectory(urdf, samples, Options());
  double largest_margin_gap = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const LegModel& leg = urdf.leg("LF");
    LegKinematics kin = leg.MakeKinematics();
    leg.Compute(twisted.samples[k].q[0], kin);
    const Eigen::Vector3d qd = kin.J_WF.fullPivLu().solve(Eigen::Vector3d(-*samples[k].v_WB));
    EXPECT_LT((twisted.samples[k].qd[0] - qd).norm(), 1e-9 * std::max(1.0, qd.norm())) << k;
    if (k > 1 && k < 199) {
      EXPECT_LT((twisted.samples[k].qd[0] - moving.samples[k].qd[0]).norm(), 1e-3 * std::max(1.0, qd.norm())) << k;
      largest_margin_gap = std::max(largest_margin_gap, std::abs(twisted.samples[k].margin - moving.samples[k].margin));
    }
  }
  EXPECT_LT(largest_margin_gap, 0.05);  // N
  samples[7].v_WB.reset();
  EXPECT_THROW((void)CheckTrajectory(urdf, samples, Options()), std::invalid_argument);
}

// The same bobbing, 20 times faster (3 cm at 40 Hz): the joints pass
// hyq.urdf's 12 rad/s, and those samples are infeasible with the joint and
// its speed named, dynamics counted or not.
TEST(TrajectoryTest, AJointBeyondItsSpeedLimitMakesTheSampleInfeasible) {
  const Robot urdf = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                   {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}});
  const std::vector<TrajectorySample> samples = Bobbing(40.0, 40, 0.000625);
  for (const bool dynamics : {true, false}) {
    TrajectoryOptions options = Options();
    options.leg_dynamics = dynamics;
    const TrajectoryVerdict verdict = CheckTrajectory(urdf, samples, options);
    int too_fast = 0;
    for (const SampleVerdict& s : verdict.samples) {
      if (s.reason.find("beyond its speed limit of 12 rad/s") == std::string::npos) continue;
      ++too_fast;
      EXPECT_FALSE(s.feasible);
      EXPECT_EQ(s.margin, -std::numeric_limits<double>::infinity());
      EXPECT_NE(s.reason.find("_joint) turns at "), std::string::npos) << s.reason;
    }
    EXPECT_GT(too_fast, 5);   // near the middle of each stroke
    EXPECT_LT(too_fast, 41);  // not at its ends
    EXPECT_TRUE(verdict.first_infeasible);
  }
}

// Joint angles given per sample (a whole-body planner's) instead of IK: the
// same verdicts as IK's angles; angles that do not put the foot where the
// sample says, or lie outside the limits, are refused naming the sample.
TEST(TrajectoryTest, GivenJointAnglesReplaceTheInverseKinematics) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  std::vector<TrajectorySample> samples(11);
  for (int k = 0; k <= 10; ++k) {
    samples[k].t = 0.05 * k;
    samples[k].p_WB = Eigen::Vector3d(0.01 * k, 0.0, 0.0);
    samples[k].p_WCoM = samples[k].p_WB + Eigen::Vector3d(0.02, 0.01, 0.0);
    samples[k].feet = Feet(4);
  }
  const TrajectoryVerdict by_ik = CheckTrajectory(hyq, samples, Options());
  std::vector<TrajectorySample> given = samples;
  for (int k = 0; k <= 10; ++k) {
    for (std::size_t i = 0; i < 4; ++i) given[k].joint_positions.push_back(by_ik.samples[k].q[i]);
  }
  const TrajectoryVerdict by_planner = CheckTrajectory(hyq, given, Options());
  for (int k = 0; k <= 10; ++k) {
    EXPECT_EQ(by_planner.samples[k].q, by_ik.samples[k].q);
    EXPECT_EQ(by_planner.samples[k].margin, by_ik.samples[k].margin) << k;
    EXPECT_EQ(by_planner.samples[k].binding, by_ik.samples[k].binding);
  }
  const auto message = [&](const std::vector<TrajectorySample>& motion) {
    try {
      (void)CheckTrajectory(hyq, motion, Options());
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::vector<TrajectorySample> moved = given;
  (*moved[3].joint_positions[1])[2] += 0.1;  // RF's knee: its foot is elsewhere
  EXPECT_NE(message(moved).find("samples[3] (t = 0.15 s): feet.RF is "), std::string::npos) << message(moved);
  moved = given;
  (*moved[2].joint_positions[0])[1] = 3.0;  // beyond LF's hip limit
  EXPECT_NE(message(moved).find("samples[2] (t = 0.1 s): joint_positions.LF ("), std::string::npos) << message(moved);
  moved = given;
  moved[4].joint_positions.pop_back();
  EXPECT_NE(message(moved).find("samples[4] (t = 0.2 s): joint_positions must be empty or one per foot (4), got 3"),
            std::string::npos)
      << message(moved);
}

TEST(TrajectoryTest, BadMotionsAreRefusedNamingTheSample) {
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const auto message = [&](const std::vector<TrajectorySample>& samples, TrajectoryOptions options) {
    try {
      (void)CheckTrajectory(hyq, samples, options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({}, Options()).find("at least one sample"), std::string::npos);
  std::vector<TrajectorySample> two(2);
  two[0].feet = two[1].feet = Feet(4);
  EXPECT_NE(message(two, Options()).find("samples[1] (t = 0 s): t must be finite and later"), std::string::npos);
  two[1].t = 0.1;
  two[1].feet.emplace_back("XX", Eigen::Vector3d::Zero());
  EXPECT_NE(message(two, Options()).find("samples[1] (t = 0.1 s): robot 'hyq' has no leg 'XX'"), std::string::npos)
      << message(two, Options());
  two[1].feet.pop_back();
  TrajectoryOptions weightless = Options();
  weightless.mass = 0.0;
  EXPECT_NE(message(two, weightless).find("mass"), std::string::npos);
  // A foot out of reach, and a flight phase whose CoM does not fall:
  // infeasible samples, with why.
  two[0].feet[0].second.z() = -2.0;
  two[1].feet.clear();
  const TrajectoryVerdict verdict = CheckTrajectory(hyq, two, Options());
  EXPECT_FALSE(verdict.samples[0].feasible);
  EXPECT_FALSE(verdict.samples[0].reason.empty());
  EXPECT_FALSE(verdict.samples[1].feasible);
  EXPECT_EQ(verdict.samples[1].reason.rfind("no foot is in contact (a flight phase), so the CoM must fall freely", 0),
            0u)
      << verdict.samples[1].reason;
  EXPECT_EQ(verdict.first_infeasible, 0.0);
}

}  // namespace
}  // namespace actpoly
