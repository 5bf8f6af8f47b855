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

}  // namespace

SampleVerdict CheckStance(const Robot& robot, const std::vector<FootContact>& feet, const Wrench& w,
                          const FrictionCone& friction, const StanceCheckOptions& options,
                          const ConversionBackend& dd) {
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
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, dd);
    out.exact_margin = fwp.h_rep && fwp.status == ConversionStatus::kOk ? Margin(*fwp.h_rep, w).margin
                                                                        : std::numeric_limits<double>::quiet_NaN();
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
