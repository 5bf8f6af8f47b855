#include "actpoly/motion/stance_check.h"

#include <cmath>
#include <limits>

#include "actpoly/motion/limit_names.h"
#include "actpoly/wrench/lifted_lp.h"
#include "actpoly/wrench/margin.h"
#include "actpoly/wrench/wrench_polytopes.h"

namespace actpoly {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The lifted LP's slack is capped; high enough that no real margin meets it.
constexpr double kSlackCap = 1e9;  // N

// The limit of the stance's contacts with the least slack at the LP's forces.
std::string Binding(const Robot& robot, const Stance& stance, const std::vector<RobotContact>& contacts,
                    const std::vector<Eigen::Vector3d>& forces) {
  double least = kInfinity;
  int contact = -1, row = -1;
  for (int i = 0; i < stance.num_contacts(); ++i) {
    const HPolytope& limits = stance.contacts()[i].limits;
    for (int r = 0; r < limits.num_inequalities(); ++r) {
      const double slack = limits.b()[r] - limits.A().row(r).dot(forces[i]);
      if (slack < least) least = slack, contact = i, row = r;
    }
  }
  if (contact < 0) return "";
  const ContactSets& c = stance.contacts()[contact];
  return LimitName(c, contacts[contact].kinematics.J_WF, c.limits.A().row(row).transpose(),
                   JointNames(robot.leg(c.name)));
}

// The largest n·f over F's vertices (0 for an empty F).
double MaxNormalForce(const ContactSets& c) {
  if (!c.feasible.v_rep || c.feasible.v_rep->vertices().cols() == 0) return 0.0;
  return (c.friction.Frame().col(0).transpose() * c.feasible.v_rep->vertices()).maxCoeff();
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

}  // namespace

SampleVerdict CheckStance(const Robot& robot, const std::vector<FootContact>& feet, const Wrench& w,
                          const FrictionCone& friction, const StanceCheckOptions& options, const ConversionBackend& dd,
                          ExactMarginCache* cache) {
  SampleVerdict out;
  out.margin = -kInfinity;
  if (options.exact_margin) out.exact_margin = -kInfinity;
  for (const FootContact& foot : feet) out.contacts.push_back(foot.leg);
  std::vector<RobotContact> contacts;
  for (const FootContact& foot : feet) {
    const LegModel& leg = robot.leg(foot.leg);
    std::optional<RobotContact> contact = MakeLegContact(leg, foot, friction, options.include_leg_gravity, &out.reason);
    if (!contact) return out;
    out.q.push_back(contact->q);
    out.qd.push_back(foot.qd.value_or(Eigen::VectorXd::Zero(leg.num_joints())));
    contacts.push_back(std::move(*contact));
  }
  if (contacts.empty()) {
    out.reason = "no foot is in contact (a flight phase)";
    return out;
  }
  const Stance stance(Contacts(contacts), Eigen::Vector3d::Zero(), dd);
  for (const ContactSets& c : stance.contacts()) out.max_normal_force.push_back(MaxNormalForce(c));
  if (options.exact_margin) {
    ExactMarginCache own;
    out.exact_margin = ExactMargin(stance, w, dd, cache ? *cache : own);
  }
  LiftedLp lp(stance, kSlackCap);
  const LiftedContainment lifted = lp.Contains(w);
  if (lifted.status != LpStatus::kOptimal) {
    out.reason = "no contact forces within the legs' force sets make the required wrench";
    return out;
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
  return out;
}

}  // namespace actpoly
