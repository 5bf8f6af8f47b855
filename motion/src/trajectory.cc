#include "actpoly/motion/trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "actpoly/backends/backend.h"
#include "actpoly/geometry/internal/validation.h"
#include "actpoly/wrench/lifted_lp.h"
#include "actpoly/wrench/robot_stance.h"
#include "binding_limit.h"

namespace actpoly {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The lifted LP's slack is capped; high enough that no real margin meets it.
constexpr double kSlackCap = 1e9;  // N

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
      if (!(s.R_WB.norm() > 0.5)) throw std::invalid_argument("R_WB must be a unit quaternion");
      for (const auto& [leg, p] : s.feet) internal::CheckFinite("feet." + leg, p);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(Where(k, s.t) + e.what());
    }
  }
}

// Finite differences of x_k (present where known) at times t_k: central
// where both neighbours are known, one-sided first-order speeds (and zero
// accelerations) at the ends of a run, zero for a lone sample.
void Differentiate(const std::vector<double>& t, const std::vector<std::optional<Eigen::VectorXd>>& x,
                   std::vector<Eigen::VectorXd>& xd, std::vector<Eigen::VectorXd>& xdd) {
  const std::size_t n = t.size();
  xd.assign(n, Eigen::VectorXd());
  xdd.assign(n, Eigen::VectorXd());
  for (std::size_t k = 0; k < n; ++k) {
    if (!x[k]) continue;
    const bool before = k > 0 && x[k - 1], after = k + 1 < n && x[k + 1];
    xd[k] = Eigen::VectorXd::Zero(x[k]->size());
    xdd[k] = Eigen::VectorXd::Zero(x[k]->size());
    if (before && after) {
      const double h1 = t[k] - t[k - 1], h2 = t[k + 1] - t[k];
      xd[k] = (*x[k + 1] - *x[k - 1]) / (h1 + h2);
      xdd[k] = 2.0 * ((*x[k + 1] - *x[k]) / h2 - (*x[k] - *x[k - 1]) / h1) / (h1 + h2);
    } else if (after) {
      xd[k] = (*x[k + 1] - *x[k]) / (t[k + 1] - t[k]);
    } else if (before) {
      xd[k] = (*x[k] - *x[k - 1]) / (t[k] - t[k - 1]);
    }
  }
}

// The row of the stance's contacts with the least slack at the LP's forces.
std::string Binding(const Robot& robot, const Stance& stance, const std::vector<RobotContact>& contacts,
                    const std::vector<Eigen::Vector3d>& forces) {
  double least = kInfinity;
  int contact = -1, row = -1;
  for (int i = 0; i < stance.num_contacts(); ++i) {
    const ContactSets& c = stance.contacts()[i];
    if (!c.feasible.h_rep) continue;
    const HPolytope& F = *c.feasible.h_rep;
    for (int r = 0; r < F.num_inequalities(); ++r) {
      const double slack = F.b()[r] - F.A().row(r).dot(forces[i]);
      if (slack < least) least = slack, contact = i, row = r;
    }
  }
  if (contact < 0) return "";
  return internal::NameLimit(robot.leg(stance.contacts()[contact].name), stance.contacts()[contact],
                             contacts[contact].kinematics.J_WF, row);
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
  // The joint angles of every foot in contact (inverse kinematics in the
  // base frame), leg by leg, then their finite differences.
  std::vector<std::string> legs;
  for (const auto& leg : robot.legs()) legs.push_back(leg->name());
  std::vector<std::vector<std::optional<Eigen::VectorXd>>> q(legs.size(), std::vector<std::optional<Eigen::VectorXd>>(n));
  std::vector<std::string> ik_failure(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (const auto& [name, p_WF] : samples[k].feet) {
      std::size_t l = 0;
      while (l < legs.size() && legs[l] != name) ++l;
      if (l == legs.size()) {
        try {
          (void)robot.leg(name);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(Where(k, samples[k].t) + e.what());
        }
      }
      const IkResult ik = robot.legs()[l]->InverseKinematics(R[k].transpose() * (p_WF - samples[k].p_WB));
      if (ik.ok()) {
        q[l][k] = ik.q;
      } else if (ik_failure[k].empty()) {
        ik_failure[k] = ik.message;
      }
    }
  }
  std::vector<std::vector<Eigen::VectorXd>> qd(legs.size()), qdd(legs.size());
  for (std::size_t l = 0; l < legs.size(); ++l) Differentiate(times, q[l], qd[l], qdd[l]);
  std::vector<std::optional<Eigen::VectorXd>> com(n);
  for (std::size_t k = 0; k < n; ++k) com[k] = samples[k].p_WCoM;
  std::vector<Eigen::VectorXd> com_d, com_dd;
  Differentiate(times, com, com_d, com_dd);

  const std::unique_ptr<ConversionBackend> dd = MakeBackend("dd");
  TrajectoryVerdict verdict;
  for (std::size_t k = 0; k < n; ++k) {
    if (progress) progress(k, n);
    const TrajectorySample& s = samples[k];
    SampleVerdict& out = verdict.samples.emplace_back();
    out.t = s.t;
    out.margin = -kInfinity;
    for (const auto& foot : s.feet) out.contacts.push_back(foot.first);
    if (!ik_failure[k].empty()) {
      out.reason = ik_failure[k];
      continue;
    }
    const Eigen::Matrix3d Rt = R[k].transpose();
    FrictionCone cone = options.friction;
    cone.normal = Rt * options.friction.normal;
    std::vector<RobotContact> contacts;
    for (const auto& [name, p_WF] : s.feet) {
      const std::size_t l = static_cast<std::size_t>(std::find(legs.begin(), legs.end(), name) - legs.begin());
      const LegModel& leg = *robot.legs()[l];
      FootContact foot = FootContact::AtJointAngles(name, *q[l][k], cone);
      if (options.leg_dynamics && leg.has_inertia()) {
        foot.qd = qd[l][k];
        foot.qdd = qdd[l][k];
      }
      std::string why;
      std::optional<RobotContact> contact = MakeLegContact(leg, foot, cone, options.include_leg_gravity, &why);
      if (!contact) {
        out.reason = why;
        break;
      }
      out.q.push_back(*q[l][k]);
      out.qd.push_back(foot.qd.value_or(Eigen::VectorXd::Zero(leg.num_joints())));
      contacts.push_back(std::move(*contact));
    }
    if (!out.reason.empty()) continue;
    if (contacts.empty()) {
      out.reason = "no foot is in contact (a flight phase)";
      continue;
    }
    const Stance stance(Contacts(contacts), Eigen::Vector3d::Zero(), *dd);
    const Eigen::Vector3d a_W = s.a_WCoM.value_or(Eigen::Vector3d(com_dd[k]));
    const Wrench w = RequiredWrench(options.mass, Rt * (s.p_WCoM - s.p_WB), Eigen::Vector3d::Zero(),
                                    Rt * options.gravity, Rt * a_W, Rt * s.angular_momentum_rate);
    LiftedLp lp(stance, kSlackCap);
    const LiftedContainment lifted = lp.Contains(w);
    if (lifted.status != LpStatus::kOptimal) {
      out.reason = "no contact forces within the legs' force sets make the required wrench";
      continue;
    }
    out.feasible = lifted.feasible;
    out.margin = lifted.slack;
    out.forces = lifted.forces;
    out.binding = Binding(robot, stance, contacts, lifted.forces);
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const LegKinematics& kin = contacts[i].kinematics;
      const Eigen::VectorXd h = options.include_leg_gravity ? kin.h : Eigen::VectorXd(kin.h - kin.g);
      out.torques.push_back(h - kin.J_WF.transpose() * lifted.forces[i]);
    }
    if (!out.feasible) out.reason = out.binding + " beyond its limit";
  }

  if (progress) progress(n, n);
  verdict.min_margin = kInfinity;
  for (const SampleVerdict& s : verdict.samples) {
    if (s.margin < verdict.min_margin) verdict.min_margin = s.margin, verdict.min_margin_time = s.t;
    if (!s.feasible && !verdict.first_infeasible) {
      verdict.first_infeasible = s.t;
      verdict.first_reason = s.reason;
    }
  }
  // A sample whose wrench no forces make names no limit: say which bound
  // the sample before, when that one was feasible.
  for (std::size_t k = 1; k < n && verdict.first_infeasible; ++k) {
    const SampleVerdict &before = verdict.samples[k - 1], &now = verdict.samples[k];
    if (now.t != *verdict.first_infeasible) continue;
    if (now.binding.empty() && before.feasible && !before.binding.empty()) {
      std::ostringstream reason;
      reason << now.reason << " (the last feasible sample, t = " << before.t << " s, was bound by " << before.binding
             << ")";
      verdict.first_reason = reason.str();
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (verdict.samples[k].feasible) continue;
    if (k > 0 && !verdict.samples[k - 1].feasible) {
      verdict.infeasible_intervals.back().second = verdict.samples[k].t;
    } else {
      verdict.infeasible_intervals.emplace_back(verdict.samples[k].t, verdict.samples[k].t);
    }
  }
  return verdict;
}

}  // namespace actpoly
