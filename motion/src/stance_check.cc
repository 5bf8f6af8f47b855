#include "actpoly/motion/stance_check.h"

#include <cmath>
#include <limits>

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

// The limit with the least slack at the LP's forces: its contact and its
// row of the lifted system.
std::string Binding(const Robot& robot, const LiftedSystem& system, const std::vector<Contact>& contacts,
                    const std::vector<LegKinematics>& kinematics, const std::vector<Eigen::Vector3d>& forces) {
  double least = kInfinity;
  int contact = -1;
  Eigen::Index row = -1;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::Index column = 3 * static_cast<Eigen::Index>(i);
    for (Eigen::Index r = system.first_row[i]; r < system.EndRow(i); ++r) {
      const double slack = system.b[r] - system.A.block<1, 3>(r, column).dot(forces[i].transpose());
      if (slack < least) least = slack, contact = static_cast<int>(i), row = r;
    }
  }
  if (contact < 0) return "";
  const Contact& c = contacts[contact];
  return LimitName(c.name, c.friction, kinematics[contact].J_WF, system.A.block<1, 3>(row, 3 * contact).transpose(),
                   JointNames(robot.leg(c.name)));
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

}  // namespace

SampleVerdict CheckStance(const Robot& robot, const std::vector<FootContact>& feet, const Wrench& w,
                          const FrictionCone& friction, const StanceCheckOptions& options, const ConversionBackend& dd,
                          StanceCheckWorkspace* workspace) {
  SampleVerdict out;
  out.margin = -kInfinity;
  if (options.exact_margin) out.exact_margin = -kInfinity;
  out.contacts.reserve(feet.size());
  for (const FootContact& foot : feet) out.contacts.push_back(foot.leg);
  // Each leg's contact, and its kinematics for the torques and the names.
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
    std::optional<RobotContact> contact =
        MakeLegContact(leg, foot, friction, options.include_leg_gravity, &out.reason, scratch);
    if (!contact) return out;
    out.q.push_back(std::move(contact->q));
    out.qd.push_back(foot.qd.value_or(Eigen::VectorXd::Zero(leg.num_joints())));
    contacts.push_back(std::move(contact->contact));
    kinematics.push_back(std::move(contact->kinematics));
  }
  if (contacts.empty()) {
    out.reason = "no foot is in contact (a flight phase)";
    return out;
  }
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
  out.binding = Binding(robot, system, contacts, kinematics, lifted.forces);
  out.torques.reserve(contacts.size());
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const LegKinematics& kin = kinematics[i];
    Eigen::VectorXd& tau = out.torques.emplace_back(kin.h - kin.J_WF.transpose() * lifted.forces[i]);
    if (!options.include_leg_gravity) tau -= kin.g;
  }
  if (!out.feasible) out.reason = out.binding + " beyond its limit";
  if (workspace) workspace->kinematics = std::move(kinematics);
  return out;
}

}  // namespace actpoly
