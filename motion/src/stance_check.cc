#include "actpoly/motion/stance_check.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "actpoly/geometry/dual_simplex.h"
#include "actpoly/geometry/tolerances.h"
#include "actpoly/motion/limit_names.h"
#include "actpoly/wrench/lifted_lp.h"
#include "actpoly/wrench/margin.h"
#include "actpoly/wrench/wrench_polytopes.h"

namespace actpoly {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The lifted LP's slack is capped; high enough that no real margin meets it.
constexpr double kSlackCap = 1e9;  // N

// Every limit whose slack at the LP's forces is within kBindingTolerance of
// the least, named, by contact in the stance's order and within a contact in
// Limit's order; a contact that would have to pull (f·n < 0, beyond the same
// tolerance) with one of its friction faces among them is named once for
// that, not by its faces.
struct BindingLimit {
  std::string name;
  bool pull = false;  ///< a contact that would have to pull
};

std::vector<BindingLimit> BindingLimits(const Robot& robot, const LiftedSystem& system,
                                        const std::vector<Contact>& contacts,
                                        const std::vector<LegKinematics>& kinematics,
                                        const std::vector<Eigen::Vector3d>& forces) {
  Eigen::VectorXd slack(system.A.rows());
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::Index column = 3 * static_cast<Eigen::Index>(i);
    for (Eigen::Index r = system.first_row[i]; r < system.EndRow(i); ++r) {
      slack[r] = system.b[r] - system.A.block<1, 3>(r, column).dot(forces[i].transpose());
    }
  }
  std::vector<BindingLimit> names;
  if (slack.size() == 0) return names;
  const double least = slack.minCoeff();
  if (!std::isfinite(least)) return names;
  const double tolerance = kBindingTolerance * std::max(1.0, std::abs(least));
  std::vector<Limit> tight;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    const Eigen::Index column = 3 * static_cast<Eigen::Index>(i);
    std::optional<LimitNamer> namer;  // made only for a contact with a tight row
    tight.clear();
    for (Eigen::Index r = system.first_row[i]; r < system.EndRow(i); ++r) {
      if (slack[r] > least + tolerance) continue;
      if (!namer) namer.emplace(c.name, c.friction, kinematics[i].J_WF, JointNames(robot.leg(c.name)));
      tight.push_back(namer->Identify(system.A.block<1, 3>(r, column).transpose()));
    }
    if (tight.empty()) continue;
    std::sort(tight.begin(), tight.end());
    const double f_n = forces[i].dot(c.friction.Frame().col(0));
    bool pull_named = false;
    for (Limit& limit : tight) {
      if (limit.kind == Limit::Kind::kFrictionFace && f_n < -tolerance) {
        if (!pull_named) {
          std::ostringstream pull;
          pull << std::setprecision(4) << c.name << " would have to pull (f_n = " << f_n << " N)";
          names.push_back({pull.str(), true});
          pull_named = true;
        }
        continue;
      }
      names.push_back({std::move(limit.name), false});
    }
  }
  return names;
}

// The names of `limits` (all, or only those that are pulls or not) joined
// by ", ".
std::string Joined(const std::vector<BindingLimit>& limits, std::optional<bool> pull = std::nullopt) {
  std::size_t length = 0;
  for (const BindingLimit& limit : limits) length += limit.name.size() + 2;
  std::string out;
  out.reserve(length);
  for (const BindingLimit& limit : limits) {
    if (pull && limit.pull != *pull) continue;
    if (!out.empty()) out += ", ";
    out += limit.name;
  }
  return out;
}

// Why a stance whose binding limits are `limits` is infeasible: the pulling
// contacts, then the limits the forces go beyond.
std::string Infeasibility(const std::vector<BindingLimit>& limits) {
  const auto beyond = std::count_if(limits.begin(), limits.end(), [](const BindingLimit& l) { return !l.pull; });
  std::string reason = Joined(limits, true);
  if (beyond > 0) {
    reason += (reason.empty() ? "" : "; ") + Joined(limits, false) +
              (beyond == 1 ? " beyond its limit" : " beyond their limits");
  }
  return reason;
}

// The largest n·f that contact i's limits allow within its box: 0 when they
// allow none, ∞ when n·f is unbounded.
double MaxNormalForce(const LiftedSystem& system, std::size_t i, const Eigen::Vector3d& n) {
  const Eigen::Index first = system.first_row[i], end = system.EndRow(i);
  const Eigen::Index column = 3 * static_cast<Eigen::Index>(i);
  DualSimplex lp(system.A.block(first, column, end - first, 3), Eigen::MatrixXd(0, 3), system.lower.segment<3>(column),
                 system.upper.segment<3>(column));
  const LinearProgramResult result =
      lp.Maximise(n, system.b.segment(first, end - first), Eigen::VectorXd(0), kRelativeQueryTolerance);
  if (result.status == LpStatus::kUnbounded) return kInfinity;
  return result.status == LpStatus::kOptimal ? result.value : 0.0;
}

// What the FWP of `stance` depends on: each contact's limit rows and its
// wrench map, stacked.
Eigen::VectorXd FwpKey(const Stance& stance) {
  std::vector<double> key;
  for (int i = 0; i < stance.num_contacts(); ++i) {
    const HPolytope& limits = stance.contacts()[i].limits;
    key.insert(key.end(), limits.A().data(), limits.A().data() + limits.A().size());
    key.insert(key.end(), limits.b().data(), limits.b().data() + limits.b().size());
    const Eigen::Matrix<double, 6, 3> G = stance.G(i);
    key.insert(key.end(), G.data(), G.data() + G.size());
  }
  return Eigen::Map<const Eigen::VectorXd>(key.data(), static_cast<Eigen::Index>(key.size()));
}

// The FWP's margin of w, from the cache when the stance is the cached one.
double ExactMargin(const Stance& stance, const Wrench& w, const ConversionBackend& dd, ExactMarginCache& cache) {
  const Eigen::VectorXd key = FwpKey(stance);
  if (cache.computed == 0 || key.size() != cache.key.size() || key != cache.key) {
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, dd);
    cache.key = key;
    cache.fwp.reset();
    if (fwp.h_rep && fwp.status == ConversionStatus::kOk) cache.fwp = *fwp.h_rep;
    ++cache.computed;
  }
  return cache.fwp ? Margin(*cache.fwp, w).margin : std::numeric_limits<double>::quiet_NaN();
}

// A flight phase's verdict: feasible when the wrench the CoM's motion needs
// is zero within kFlightTolerance (the CoM falls freely, the angular
// momentum stays), its margin +∞ (no limit applies); else infeasible, −∞,
// saying how far the motion is from falling freely.
SampleVerdict Flight(const Wrench& w, const StanceCheckOptions& options) {
  SampleVerdict out;
  const double weight = options.mass * options.gravity.norm();
  const double force = w.head<3>().norm(), moment = w.tail<3>().norm();
  // The moment's bound is the force's over a lever of 1 m.
  out.feasible = force <= kFlightTolerance * weight && moment <= kFlightTolerance * weight;
  out.margin = out.feasible ? kInfinity : -kInfinity;
  if (options.exact_margin) out.exact_margin = out.margin;
  if (!out.feasible) {
    std::ostringstream reason;
    reason << std::setprecision(4) << "no foot is in contact (a flight phase), so the CoM must fall freely (a = g) "
           << "with its angular momentum constant; this motion needs " << force << " N and " << moment
           << " N·m from the ground";
    out.reason = reason.str();
  }
  return out;
}

}  // namespace

SampleVerdict CheckStance(const Robot& robot, const std::vector<FootContact>& feet, const Wrench& w,
                          const FrictionCone& friction, const Eigen::Matrix3d& R_WB, const StanceCheckOptions& options,
                          const ConversionBackend& dd, StanceCheckWorkspace* workspace) {
  SampleVerdict out;
  out.margin = -kInfinity;
  if (options.exact_margin) out.exact_margin = -kInfinity;
  out.contacts.reserve(feet.size());
  for (const FootContact& foot : feet) out.contacts.push_back(foot.leg);
  // Each leg's contact, and its kinematics for the torques and the names.
  const Eigen::Vector3d leg_gravity = LegGravity(options.include_leg_gravity, R_WB.transpose() * options.gravity);
  std::vector<Contact> contacts;
  std::vector<LegKinematics> kinematics;
  contacts.reserve(feet.size());
  kinematics.reserve(feet.size());
  out.q.reserve(feet.size());
  out.qd.reserve(feet.size());
  for (const FootContact& foot : feet) {
    const LegModel& leg = robot.leg(foot.leg);
    const std::size_t i = contacts.size();
    LegKinematics* scratch = workspace && i < workspace->kinematics.size() ? &workspace->kinematics[i] : nullptr;
    std::optional<RobotContact> contact = MakeLegContact(leg, foot, friction, leg_gravity, &out.reason, scratch);
    if (!contact) return out;
    out.q.push_back(std::move(contact->q));
    out.qd.push_back(foot.qd.value_or(Eigen::VectorXd::Zero(leg.num_joints())));
    contacts.push_back(std::move(contact->contact));
    kinematics.push_back(std::move(contact->kinematics));
  }
  if (contacts.empty()) return Flight(w, options);
  // The lifted system without converting any set when the legs allow it
  // (the per-sample path); the Stance's conversions when they do not, or
  // when the exact FWP is wanted.
  LiftedSystem own_system;
  LiftedSystem& system = workspace ? workspace->system : own_system;
  const bool direct = MakeLiftedSystem(contacts, Eigen::Vector3d::Zero(), system);
  std::optional<Stance> stance;
  if (!direct || options.exact_margin) stance.emplace(contacts, Eigen::Vector3d::Zero(), dd);
  if (!direct) system = MakeLiftedSystem(*stance);
  for (std::size_t i = 0; i < contacts.size() && options.max_normal_force; ++i) {
    out.max_normal_force.push_back(MaxNormalForce(system, i, contacts[i].friction.Frame().col(0)));
  }
  if (options.exact_margin) {
    ExactMarginCache own;
    out.exact_margin = ExactMargin(*stance, w, dd, workspace ? workspace->exact : own);
  }
  std::optional<LiftedLp> own_lp;
  std::optional<LiftedLp>& lp = workspace ? workspace->lp : own_lp;
  if (lp && lp->Fits(system)) {
    lp->Update(system, kSlackCap);
  } else {
    lp.emplace(system, kSlackCap);
  }
  const LiftedContainment lifted = lp->Contains(w);
  if (lifted.status != LpStatus::kOptimal) {
    out.reason = "no contact forces within the legs' force sets make the required wrench";
    return out;
  }
  out.feasible = lifted.feasible;
  out.margin = lifted.slack;
  out.forces = lifted.forces;
  const std::vector<BindingLimit> binding = BindingLimits(robot, system, contacts, kinematics, lifted.forces);
  out.binding = Joined(binding);
  out.torques.reserve(contacts.size());
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const LegKinematics& kin = kinematics[i];
    out.torques.push_back(kin.h - kin.J_WF.transpose() * lifted.forces[i]);
  }
  if (!out.feasible) out.reason = Infeasibility(binding);
  if (workspace) workspace->kinematics = std::move(kinematics);
  return out;
}

}  // namespace actpoly
