#include "actpoly/motion/trajectory.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "actpoly/backends/backend.h"
#include "actpoly/geometry/internal/validation.h"
#include "actpoly/motion/limit_names.h"

namespace actpoly {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string Where(std::size_t k, double t) {
  std::ostringstream where;
  where << "samples[" << k << "] (t = " << t << " s): ";
  return where.str();
}

void CheckSamples(const std::vector<TrajectorySample>& samples, const TrajectoryOptions& options) {
  if (samples.empty()) throw std::invalid_argument("a trajectory needs at least one sample");
  if (!std::isfinite(options.mass) || options.mass <= 0.0) {
    throw std::invalid_argument("mass = " + std::to_string(options.mass) + " kg must be finite and positive");
  }
  internal::CheckFinite("gravity", options.gravity);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const TrajectorySample& s = samples[k];
    try {
      if (!std::isfinite(s.t) || (k > 0 && !(s.t > samples[k - 1].t))) {
        throw std::invalid_argument("t must be finite and later than the sample before");
      }
      internal::CheckFinite("p_WCoM", s.p_WCoM);
      if (s.a_WCoM) internal::CheckFinite("a_WCoM", *s.a_WCoM);
      internal::CheckFinite("angular_momentum_rate", s.angular_momentum_rate);
      internal::CheckFinite("p_WB", s.p_WB);
      internal::CheckFinite("R_WB", s.R_WB.coeffs());
      if (s.v_WB.has_value() != samples[0].v_WB.has_value()) {
        throw std::invalid_argument("v_WB must be given at every sample or at none");
      }
      if (s.v_WB) internal::CheckFinite("v_WB", *s.v_WB);
      if (s.omega_WB) internal::CheckFinite("omega_WB", *s.omega_WB);
      if (!(s.R_WB.norm() > 0.5)) throw std::invalid_argument("R_WB must be a unit quaternion");
      for (const auto& [leg, p] : s.feet) internal::CheckFinite("feet." + leg, p);
      if (!s.joint_positions.empty() && s.joint_positions.size() != s.feet.size()) {
        throw std::invalid_argument("joint_positions must be empty or one per foot (" + std::to_string(s.feet.size()) +
                                    "), got " + std::to_string(s.joint_positions.size()));
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(Where(k, s.t) + e.what());
    }
  }
}

// The second derivative at the three known samples a < b < c of the
// parabola through them (exact for a quadratic motion).
Eigen::VectorXd SecondDifference(const std::vector<double>& t, const std::vector<std::optional<Eigen::VectorXd>>& x,
                                 std::size_t a, std::size_t b, std::size_t c) {
  const double h1 = t[b] - t[a], h2 = t[c] - t[b];
  return 2.0 * ((*x[c] - *x[b]) / h2 - (*x[b] - *x[a]) / h1) / (h1 + h2);
}

// Finite differences of x_k (present where known) at times t_k: central
// where both neighbours are known; at the ends of a run, one-sided
// first-order speeds and the second difference of the run's first (or
// last) three samples (zero for a run of two); zero for a lone sample. The
// second derivatives only when xdd is not null.
void Differentiate(const std::vector<double>& t, const std::vector<std::optional<Eigen::VectorXd>>& x,
                   std::vector<Eigen::VectorXd>& xd, std::vector<Eigen::VectorXd>* xdd) {
  const std::size_t n = t.size();
  xd.assign(n, Eigen::VectorXd());
  if (xdd) xdd->assign(n, Eigen::VectorXd());
  const auto known = [&](std::size_t k) { return k < n && x[k].has_value(); };
  for (std::size_t k = 0; k < n; ++k) {
    if (!x[k]) continue;
    const bool before = k > 0 && known(k - 1), after = known(k + 1);
    xd[k] = Eigen::VectorXd::Zero(x[k]->size());
    if (xdd) (*xdd)[k] = Eigen::VectorXd::Zero(x[k]->size());
    if (before && after) {
      const double h1 = t[k] - t[k - 1], h2 = t[k + 1] - t[k];
      xd[k] = (*x[k + 1] - *x[k - 1]) / (h1 + h2);
      if (xdd) (*xdd)[k] = SecondDifference(t, x, k - 1, k, k + 1);
    } else if (after) {
      xd[k] = (*x[k + 1] - *x[k]) / (t[k + 1] - t[k]);
      if (xdd && known(k + 2)) (*xdd)[k] = SecondDifference(t, x, k, k + 1, k + 2);
    } else if (before) {
      xd[k] = (*x[k] - *x[k - 1]) / (t[k] - t[k - 1]);
      if (xdd && k >= 2 && known(k - 2)) (*xdd)[k] = SecondDifference(t, x, k - 2, k - 1, k);
    }
  }
}

// The joint angles of every foot in contact, by inverse kinematics in the
// base frame: q[leg][sample] (empty where the leg swings or IK failed, and
// then the first failure's message in ik_failure[sample]).
struct JointAngles {
  std::vector<std::vector<std::optional<Eigen::VectorXd>>> q;
  std::vector<std::string> ik_failure;
};

std::size_t LegIndex(const Robot& robot, const std::string& name) {
  std::size_t l = 0;
  while (l < robot.legs().size() && robot.legs()[l]->name() != name) ++l;
  return l;
}

// Joint angles a planner gave for a foot at p_BF (base frame), checked;
// the errors name sample k at time t.
Eigen::VectorXd GivenJointAngles(const LegModel& leg, const Eigen::VectorXd& q, const Eigen::Vector3d& p_BF,
                                 std::size_t k, double t, LegKinematics& kinematics) {
  if (q.size() != leg.num_joints() || !q.allFinite() || !leg.WithinJointLimits(q)) {
    std::ostringstream problem;
    problem << "joint_positions." << leg.name() << " (" << q.transpose() << ") must be " << leg.num_joints()
            << " finite angles within [" << leg.q_min().transpose() << "] … [" << leg.q_max().transpose() << "]";
    throw std::invalid_argument(Where(k, t) + problem.str());
  }
  leg.Compute(q, kinematics);
  const double gap = (kinematics.p_WF - p_BF).norm();
  if (!(gap <= kGivenFootTolerance)) {
    std::ostringstream problem;
    problem << "feet." << leg.name() << " is " << gap << " m from where joint_positions." << leg.name()
            << " put the foot (at most " << kGivenFootTolerance << " m)";
    throw std::invalid_argument(Where(k, t) + problem.str());
  }
  return q;
}

JointAngles SolveJointAngles(const Robot& robot, const std::vector<TrajectorySample>& samples,
                             const std::vector<Eigen::Matrix3d>& R) {
  const std::size_t n = samples.size();
  JointAngles angles{std::vector<std::vector<std::optional<Eigen::VectorXd>>>(
                         robot.legs().size(), std::vector<std::optional<Eigen::VectorXd>>(n)),
                     std::vector<std::string>(n)};
  std::vector<LegKinematics> kinematics;  // per leg, for the given angles' check
  for (const auto& leg : robot.legs()) kinematics.push_back(leg->MakeKinematics());
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < samples[k].feet.size(); ++i) {
      const auto& [name, p_WF] = samples[k].feet[i];
      const std::size_t l = LegIndex(robot, name);
      if (l == robot.legs().size()) {
        try {
          (void)robot.leg(name);  // throws, listing the legs
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(Where(k, samples[k].t) + e.what());
        }
      }
      const LegModel& leg = *robot.legs()[l];
      const Eigen::Vector3d p_BF = R[k].transpose() * (p_WF - samples[k].p_WB);
      if (!samples[k].joint_positions.empty() && samples[k].joint_positions[i]) {
        angles.q[l][k] = GivenJointAngles(leg, *samples[k].joint_positions[i], p_BF, k, samples[k].t, kinematics[l]);
        continue;
      }
      // From the last sample's angles when the foot was down then too.
      const Eigen::VectorXd* seed = k > 0 && angles.q[l][k - 1] ? &*angles.q[l][k - 1] : nullptr;
      const IkResult ik = leg.InverseKinematics(p_BF, seed);
      if (ik.ok()) {
        angles.q[l][k] = ik.q;
      } else if (angles.ik_failure[k].empty()) {
        angles.ik_failure[k] = ik.message;
      }
    }
  }
  return angles;
}

// Joint speeds from the base's twist, where the leg is down (its foot
// still): the foot's velocity in the base frame, Rᵀ(−v_WB − ω × (p_WF −
// p_WB)), through J⁻¹ (least squares for n ≠ 3).
std::vector<Eigen::VectorXd> SpeedsFromTwist(const LegModel& leg, const std::vector<TrajectorySample>& samples,
                                             const std::vector<Eigen::Matrix3d>& R,
                                             const std::vector<std::optional<Eigen::VectorXd>>& q) {
  std::vector<Eigen::VectorXd> qd(samples.size());
  LegKinematics kinematics = leg.MakeKinematics();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (!q[k]) continue;
    const TrajectorySample& s = samples[k];
    const auto foot = std::find_if(s.feet.begin(), s.feet.end(), [&](const auto& f) { return f.first == leg.name(); });
    const Eigen::Vector3d omega = s.omega_WB.value_or(Eigen::Vector3d::Zero());
    const Eigen::Vector3d v_BF = R[k].transpose() * (-*s.v_WB - omega.cross(foot->second - s.p_WB));
    leg.Compute(*q[k], kinematics);
    qd[k] = kinematics.J_WF.completeOrthogonalDecomposition().solve(v_BF);
  }
  return qd;
}

// The verdict of a sample that is not checked, and why: with its feet's
// joint angles and speeds when they are known.
SampleVerdict Unanswered(const TrajectorySample& s, const TrajectoryOptions& options, std::string reason,
                         const std::vector<const Eigen::VectorXd*>& q = {},
                         const std::vector<const Eigen::VectorXd*>& qd = {}) {
  SampleVerdict out;
  out.t = s.t;
  out.margin = -kInfinity;
  for (const auto& foot : s.feet) out.contacts.push_back(foot.first);
  for (const Eigen::VectorXd* angles : q) out.q.push_back(*angles);
  for (const Eigen::VectorXd* speeds : qd) out.qd.push_back(*speeds);
  out.reason = std::move(reason);
  if (options.exact_margin) out.exact_margin = -kInfinity;
  return out;
}

// One sample's verdict, from its joint angles, speeds and accelerations
// (per leg) and the CoM's acceleration in the world frame: a joint beyond
// its speed limit, else CheckStance in the base frame. `feet` is the
// storage of the feet's contacts, reused from sample to sample.
SampleVerdict CheckSample(const Robot& robot, const TrajectorySample& s, const Eigen::Matrix3d& R,
                          const std::vector<const Eigen::VectorXd*>& q, const std::vector<const Eigen::VectorXd*>& qd,
                          const std::vector<const Eigen::VectorXd*>& qdd, const Eigen::Vector3d& a_W,
                          const TrajectoryOptions& options, const ConversionBackend& dd,
                          StanceCheckWorkspace& workspace, std::vector<FootContact>& feet) {
  const Eigen::Matrix3d Rt = R.transpose();
  FrictionCone cone = options.friction;
  cone.normal = Rt * options.friction.normal;
  // Written over the last sample's contacts, whose vectors keep their
  // storage: every field as FootContact::AtJointAngles sets it, then the
  // leg's speeds, accelerations and torque-speed curves where its dynamics
  // count.
  feet.resize(s.feet.size(), FootContact("", Eigen::Vector3d::Zero()));
  for (std::size_t i = 0; i < s.feet.size(); ++i) {
    const LegModel& leg = robot.leg(s.feet[i].first);
    if (!leg.SpeedLimitViolation(*qd[i]).empty()) {  // named only then
      return Unanswered(s, options, "leg '" + leg.name() + "': " + leg.SpeedLimitViolation(*qd[i], JointNames(leg)), q,
                        qd);
    }
    FootContact& foot = feet[i];
    foot.leg = s.feet[i].first;
    foot.p_WF.setZero();
    foot.q = *q[i];
    foot.friction = cone;
    foot.tau_min.reset();
    foot.tau_max.reset();
    foot.qd.reset();
    foot.qdd.reset();
    foot.torque_speed.reset();
    if (options.leg_dynamics && leg.has_inertia()) {
      foot.qd = *qd[i];
      foot.qdd = *qdd[i];
      if (const auto curves = options.torque_speed.find(leg.name()); curves != options.torque_speed.end()) {
        foot.torque_speed = curves->second;
      }
    }
  }
  const Wrench w = RequiredWrench(options.mass, Rt * (s.p_WCoM - s.p_WB), Eigen::Vector3d::Zero(), Rt * options.gravity,
                                  Rt * a_W, Rt * s.angular_momentum_rate);
  SampleVerdict out = CheckStance(robot, feet, w, cone, R, options, dd, &workspace);
  out.t = s.t;
  // The speeds the speed limits were checked at, whether or not the legs'
  // dynamics counted (CheckStance knows them only when they did).
  for (std::size_t i = 0; i < out.qd.size(); ++i) out.qd[i] = *qd[i];
  return out;
}

// The whole motion's verdict from its samples'.
void Summarise(TrajectoryVerdict& verdict) {
  const std::vector<SampleVerdict>& samples = verdict.samples;
  verdict.min_margin = kInfinity;
  verdict.samples_without_margin = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const SampleVerdict& s = samples[k];
    if (!std::isfinite(s.margin)) {
      ++verdict.samples_without_margin;
    } else if (s.margin < verdict.min_margin) {
      verdict.min_margin = s.margin, verdict.min_margin_time = s.t;
    }
    if (!s.feasible) {
      if (k > 0 && !samples[k - 1].feasible) {
        verdict.infeasible_intervals.back().second = s.t;
      } else {
        verdict.infeasible_intervals.emplace_back(s.t, s.t);
      }
    }
    if (s.feasible || verdict.first_infeasible) continue;
    verdict.first_infeasible = s.t;
    verdict.first_reason = s.reason;
    // A stance whose wrench no forces make names no limit: say which bound
    // the sample before, when that one was feasible.
    if (s.binding.empty() && !s.contacts.empty() && k > 0 && samples[k - 1].feasible &&
        !samples[k - 1].binding.empty()) {
      std::ostringstream reason;
      reason << s.reason << " (the last feasible sample, t = " << samples[k - 1].t << " s, was bound by "
             << samples[k - 1].binding << ")";
      verdict.first_reason = reason.str();
    }
  }
  if (verdict.samples_without_margin == static_cast<int>(samples.size())) {
    verdict.min_margin = -kInfinity;
    verdict.min_margin_time = samples.front().t;
  }
}

}  // namespace

TrajectoryVerdict CheckTrajectory(const Robot& robot, const std::vector<TrajectorySample>& samples,
                                  const TrajectoryOptions& options,
                                  const std::function<void(std::size_t done, std::size_t total)>& progress) {
  CheckSamples(samples, options);
  options.friction.Validate();
  const std::size_t n = samples.size();
  std::vector<double> times(n);
  std::vector<Eigen::Matrix3d> R(n);
  for (std::size_t k = 0; k < n; ++k) {
    times[k] = samples[k].t;
    R[k] = samples[k].R_WB.normalized().toRotationMatrix();
  }
  // Joint angles leg by leg, then their finite differences, and the CoM's.
  const JointAngles angles = SolveJointAngles(robot, samples, R);
  const std::size_t legs = robot.legs().size();
  std::vector<std::vector<Eigen::VectorXd>> qd(legs), qdd(legs);
  for (std::size_t l = 0; l < legs; ++l) {
    // Accelerations only where the leg's dynamics count (CheckSample), else
    // empty.
    const LegModel& leg = *robot.legs()[l];
    const bool dynamic = options.leg_dynamics && leg.has_inertia();
    Differentiate(times, angles.q[l], qd[l], dynamic ? &qdd[l] : nullptr);
    if (!dynamic) qdd[l].assign(n, Eigen::VectorXd());
    if (!samples[0].v_WB) continue;
    // Speeds from the twist, accelerations their finite differences.
    const std::vector<Eigen::VectorXd> from_twist = SpeedsFromTwist(leg, samples, R, angles.q[l]);
    std::vector<std::optional<Eigen::VectorXd>> known(n);
    for (std::size_t k = 0; k < n; ++k) {
      if (angles.q[l][k]) known[k] = from_twist[k];
    }
    if (dynamic) Differentiate(times, known, qdd[l], nullptr);
    for (std::size_t k = 0; k < n; ++k) {
      if (angles.q[l][k]) qd[l][k] = from_twist[k];
    }
  }
  std::vector<std::optional<Eigen::VectorXd>> com(n);
  for (std::size_t k = 0; k < n; ++k) com[k] = samples[k].p_WCoM;
  std::vector<Eigen::VectorXd> com_d, com_dd;
  Differentiate(times, com, com_d, &com_dd);

  const std::unique_ptr<ConversionBackend> dd = MakeBackend("dd");
  StanceCheckWorkspace workspace;
  TrajectoryVerdict verdict;
  verdict.samples.reserve(n);
  std::vector<const Eigen::VectorXd*> q, speed, acceleration;  // the sample's feet's
  std::vector<FootContact> feet;
  for (std::size_t k = 0; k < n; ++k) {
    if (progress) progress(k, n);
    const TrajectorySample& s = samples[k];
    if (!angles.ik_failure[k].empty()) {
      verdict.samples.push_back(Unanswered(s, options, angles.ik_failure[k]));
      continue;
    }
    q.clear();
    speed.clear();
    acceleration.clear();
    for (const auto& foot : s.feet) {
      const std::size_t l = LegIndex(robot, foot.first);
      q.push_back(&*angles.q[l][k]);
      speed.push_back(&qd[l][k]);
      acceleration.push_back(&qdd[l][k]);
    }
    const Eigen::Vector3d a_W = s.a_WCoM.value_or(Eigen::Vector3d(com_dd[k]));
    verdict.samples.push_back(CheckSample(robot, s, R[k], q, speed, acceleration, a_W, options, *dd, workspace, feet));
  }
  if (progress) progress(n, n);
  verdict.fwp_computations = workspace.exact.computed;
  Summarise(verdict);
  return verdict;
}

}  // namespace actpoly
