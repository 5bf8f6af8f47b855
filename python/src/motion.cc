// Motions checked sample by sample.

#include <algorithm>
#include <limits>
#include <optional>

#include "actpoly/backends/backend.h"
#include "actpoly/motion/force_map.h"
#include "actpoly/motion/trajectory.h"
#include "actpoly/scenario/trajectory_file.h"
#include "bindings.h"

namespace actpoly::python {
namespace {

/** A TrajectoryVerdict as arrays over the samples. */
struct TrajectoryCheck {
  Eigen::VectorXd t, margin;
  std::vector<bool> feasible;
  std::vector<std::string> binding, reason;
  std::optional<double> first_infeasible;
  std::string first_reason;
  double min_margin = 0.0, min_margin_time = 0.0;
  int samples_without_margin = 0;
  Eigen::VectorXd exact_margin;
  int fwp_computations = 0;
};

std::vector<TrajectorySample> Samples(const Eigen::VectorXd& t, const Eigen::MatrixXd& com_points,
                                      const std::map<std::string, Eigen::MatrixXd>& feet,
                                      const std::map<std::string, std::vector<bool>>& contact) {
  const Eigen::Index n = t.size();
  const Eigen::MatrixXd com = ColumnsArgument(com_points, 3, "com");
  if (com.cols() != n) throw std::invalid_argument("com must be 3 x n, n = len(t) = " + std::to_string(n));
  std::vector<TrajectorySample> samples(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    samples[static_cast<std::size_t>(k)].t = t[k];
    samples[static_cast<std::size_t>(k)].p_WCoM = com.col(k);
  }
  for (const auto& [leg, points] : feet) {
    const Eigen::MatrixXd positions = ColumnsArgument(points, 3, "feet['" + leg + "']");
    if (positions.cols() != n) throw std::invalid_argument("feet['" + leg + "'] must be 3 x n, n = len(t)");
    const auto down = contact.find(leg);
    if (down != contact.end() && static_cast<Eigen::Index>(down->second.size()) != n) {
      throw std::invalid_argument("contact['" + leg + "'] must have n = len(t) entries");
    }
    for (Eigen::Index k = 0; k < n; ++k) {
      if (down == contact.end() || down->second[static_cast<std::size_t>(k)]) {
        samples[static_cast<std::size_t>(k)].feet.emplace_back(leg, positions.col(k));
      }
    }
  }
  for (const auto& [leg, flags] : contact) {
    if (feet.find(leg) == feet.end()) throw std::invalid_argument("contact['" + leg + "'] names no foot of `feet`");
  }
  return samples;
}

// Joint angles a planner gives, {leg: (joints, n)}, onto the samples where
// the leg is down.
void GiveJointAngles(const Robot& robot, const std::map<std::string, Eigen::MatrixXd>& joint_positions,
                     std::vector<TrajectorySample>& samples) {
  for (const auto& [leg, angles] : joint_positions) {
    const std::string name = "joint_positions['" + leg + "']";
    const Eigen::MatrixXd q = ColumnsArgument(angles, robot.leg(leg).num_joints(), name);
    if (q.cols() != static_cast<Eigen::Index>(samples.size())) {
      throw std::invalid_argument(name + " must be joints x n, n = len(t)");
    }
    bool named = false;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      TrajectorySample& s = samples[k];
      for (std::size_t i = 0; i < s.feet.size(); ++i) {
        if (s.feet[i].first != leg) continue;
        s.joint_positions.resize(s.feet.size());
        s.joint_positions[i] = q.col(static_cast<Eigen::Index>(k));
        named = true;
      }
    }
    if (!named) throw std::invalid_argument(name + " names no foot of `feet` in contact");
  }
}

TrajectoryCheck Arrays(const Eigen::VectorXd& t, const TrajectoryVerdict& verdict) {
  TrajectoryCheck check{t,
                        Eigen::VectorXd(t.size()),
                        {},
                        {},
                        {},
                        verdict.first_infeasible,
                        verdict.first_reason,
                        verdict.min_margin,
                        verdict.min_margin_time,
                        verdict.samples_without_margin,
                        Eigen::VectorXd::Constant(t.size(), std::numeric_limits<double>::quiet_NaN()),
                        verdict.fwp_computations};
  for (std::size_t k = 0; k < verdict.samples.size(); ++k) {
    const SampleVerdict& s = verdict.samples[k];
    check.margin[static_cast<Eigen::Index>(k)] = s.margin;
    check.feasible.push_back(s.feasible);
    check.binding.push_back(s.binding);
    check.reason.push_back(s.reason);
    if (s.exact_margin) check.exact_margin[static_cast<Eigen::Index>(k)] = *s.exact_margin;
  }
  return check;
}

void BindTrajectoryCheck(py::module_& m) {
  py::class_<TrajectoryCheck>(m, "TrajectoryCheck", "A motion's verdict, sample by sample (docs/trajectory.md).")
      .def_readonly("t", &TrajectoryCheck::t, "(n,) array: the sample times, s")
      .def_property_readonly(
          "feasible", [](const TrajectoryCheck& c) { return BoolArray(c.feasible); },
          "(n,) bool array: whether each sample's wrench is feasible")
      .def_readonly("margin", &TrajectoryCheck::margin,
                    "(n,) array: the force margin of the lifted LP, N (-inf where no forces make the wrench)")
      .def_readonly("binding", &TrajectoryCheck::binding,
                    "list of str: per sample, the binding limit named for a person (\"RH knee torque at its maximum\")")
      .def_readonly("reason", &TrajectoryCheck::reason, "list of str: per sample, why it is infeasible (or empty)")
      .def_readonly("first_infeasible", &TrajectoryCheck::first_infeasible,
                    "float or None: the first infeasible sample's time, s")
      .def_readonly("first_reason", &TrajectoryCheck::first_reason, "str: why that sample is infeasible")
      .def_readonly("min_margin", &TrajectoryCheck::min_margin,
                    "float: the smallest finite margin, N (-inf when no sample has one)")
      .def_readonly("min_margin_time", &TrajectoryCheck::min_margin_time, "float: where it is, s")
      .def_readonly("samples_without_margin", &TrajectoryCheck::samples_without_margin,
                    "int: how many samples have no finite margin (no forces make their wrench)")
      .def_readonly("exact_margin", &TrajectoryCheck::exact_margin,
                    "(n,) array: each sample's margin in the exact FWP, N (NaN unless asked for)")
      .def_readonly("fwp_computations", &TrajectoryCheck::fwp_computations,
                    "int: FWPs summed for the exact margins (one per change of stance)")
      .def("__repr__", [](const TrajectoryCheck& c) {
        const auto feasible = std::count(c.feasible.begin(), c.feasible.end(), true);
        return "TrajectoryCheck(samples=" + std::to_string(c.t.size()) + ", feasible=" + std::to_string(feasible) +
               ", first_infeasible=" + std::string(py::repr(py::cast(c.first_infeasible))) +
               ", min_margin=" + std::string(py::repr(py::float_(c.min_margin))) + ")";
      });
}

}  // namespace

void BindMotion(py::module_& m) {
  BindTrajectoryCheck(m);
  m.def(
      "check_trajectory",
      [](const Robot& robot, const Eigen::VectorXd& t, const Eigen::MatrixXd& com,
         const std::map<std::string, Eigen::MatrixXd>& feet, double mass,
         const std::map<std::string, std::vector<bool>>& contact, const FrictionCone& friction,
         bool include_leg_gravity, bool leg_dynamics, bool exact_margin,
         const std::map<std::string, Eigen::MatrixXd>& joint_positions) {
        std::vector<TrajectorySample> samples = Samples(t, com, feet, contact);
        GiveJointAngles(robot, joint_positions, samples);
        TrajectoryOptions options;
        options.exact_margin = exact_margin;
        options.mass = mass;
        options.friction = friction;
        options.include_leg_gravity = include_leg_gravity;
        options.leg_dynamics = leg_dynamics;
        return Arrays(t, CheckTrajectory(robot, samples, options));
      },
      "robot"_a, "t"_a, "com"_a, "feet"_a, "mass"_a, "contact"_a = std::map<std::string, std::vector<bool>>{},
      "friction"_a = FrictionCone{}, "include_leg_gravity"_a = true, "leg_dynamics"_a = true, "exact_margin"_a = false,
      "joint_positions"_a = std::map<std::string, Eigen::MatrixXd>{},
      Doc(R"doc(A motion checked sample by sample (docs/trajectory.md), the base at the origin.

Joint angles as given (`joint_positions`) or by IK from the previous
sample's, velocities and accelerations by finite differences; a joint
beyond its speed limit makes the sample infeasible.

Parameters
----------
{robot}
t : (n,) array
    Sample times, s, increasing.
com : (3, n) array
    The CoM per sample (world frame), m.
feet : dict
    {leg: (3, n) array} world foot positions per sample, m.
{mass}
contact : dict, default all in contact
    {leg: (n,) bools}: whether the foot is in contact at each sample.
{friction}
{include_leg_gravity}
leg_dynamics : bool, default True
    Whether the legs' M(q) qdd + c(q, qd) take part (for legs with inertias).
exact_margin : bool, default False
    Also each sample's margin in the exact FWP (summed where the stance
    changes, reused where it does not).
joint_positions : dict, default none
    {leg: (joints, n) array} joint angles a whole-body planner gives, rad,
    used instead of IK where the leg is in contact; its foot in `feet` must
    be where they put it (within 1 mm).

Returns
-------
TrajectoryCheck
    feasible, margin, binding and reason per sample; first_infeasible,
    first_reason, min_margin, min_margin_time.
)doc")
          .c_str());
  m.def(
      "leg_force_map",
      [](const Robot& robot, const std::string& leg, const py::object& feet, double mass, const Eigen::Vector3d& com,
         const FrictionCone& friction, double half_width, int cells, bool include_leg_gravity) {
        std::vector<FootContact> contacts;
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (const auto& [name, p] : FeetArgument(feet)) {
          contacts.emplace_back(name, p);
          if (name == leg) centre = p;
        }
        StanceCheckOptions options;
        options.include_leg_gravity = include_leg_gravity;
        const Wrench w = RequiredWrench(mass, com, Eigen::Vector3d::Zero(), kDefaultGravity);
        const ForceMap map = LegForceMap(robot, leg, contacts, w, friction, ForceMapGrid{centre, half_width, cells},
                                         options, *MakeBackend("dd"));
        py::dict out;
        out["x"] = map.x;
        out["z"] = map.z;
        out["max_normal_force"] = map.max_normal_force;
        out["margin"] = map.margin;
        return out;
      },
      "robot"_a, "leg"_a, "feet"_a, "mass"_a, "com"_a = Eigen::Vector3d::Zero(), "friction"_a = FrictionCone{},
      "half_width"_a = 0.25, "cells"_a = 61, "include_leg_gravity"_a = true,
      Doc(R"doc(A leg's largest normal force and the stance margin over its foot positions (docs/force_map.md).

The leg's foot moves over a cells x cells grid in the vertical x-z plane
(base frame) through where `feet` puts it, the other feet stay; at each
position IK places it (NaN where it cannot) and the stance is checked for
the static wrench of `mass` at `com`.

Parameters
----------
{robot}
leg : str
    The leg whose foot moves (one of `feet`).
{feet}
{mass}
com : (3,) array, default the origin
    The CoM, base frame, m.
{friction}
half_width : float, default 0.25
    m, of the grid around the foot, in x and in z.
cells : int, default 61
    Per side, in [2, 1001].
{include_leg_gravity}

Returns
-------
dict
    x, z: (cells,) arrays of the cell centres, m; max_normal_force and
    margin: (cells, cells) arrays (rows z, columns x), N, NaN where the foot
    cannot be placed.
)doc")
          .c_str());
  m.def(
      "_check_trajectory_file_json",
      [](const std::string& path) {
        const TrajectoryFile file = LoadTrajectory(path);
        return TrajectoryVerdictJson(file, CheckTrajectory(*file.robot, file.samples, file.options));
      },
      "path"_a);
}

}  // namespace actpoly::python
