// Leg models and robots.

#include "actpoly/legs/callback_leg.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/robot.h"
#include "actpoly/legs/urdf_leg.h"
#include "bindings.h"

namespace actpoly::python {
namespace {

HyQLegName ParseHyQLeg(const std::string& name) {
  for (const HyQLegName leg : {HyQLegName::kLF, HyQLegName::kRF, HyQLegName::kLH, HyQLegName::kRH}) {
    if (ToString(leg) == name) return leg;
  }
  throw std::invalid_argument("leg \"" + name + "\": expected LF, RF, LH or RH");
}

void BindLegModel(py::module_& m) {
  py::class_<LegModel, std::shared_ptr<LegModel>>(m, "LegModel", R"doc(One leg: kinematics, dynamics and limits.

The base of `HyQLeg`, `CallbackLeg` and the URDF legs of `load_urdf_robot`;
positions and Jacobians are in the base frame, at the foot point.
)doc")
      .def_property_readonly("name", &LegModel::name, "str: the leg's name (e.g. \"LF\")")
      .def_property_readonly("num_joints", &LegModel::num_joints, "int: the joints of the leg")
      .def_property_readonly("q_min", &LegModel::q_min, "(n,) array: lower joint limits, rad")
      .def_property_readonly("q_max", &LegModel::q_max, "(n,) array: upper joint limits, rad")
      .def_property_readonly("tau_min", &LegModel::tau_min, "(n,) array: lower joint-torque limits, N m")
      .def_property_readonly("tau_max", &LegModel::tau_max, "(n,) array: upper joint-torque limits, N m")
      .def_property_readonly("has_inertia", &LegModel::has_inertia,
                             "bool: whether compute_dynamics can move the leg (the model has link inertias)")
      .def(
          "compute",
          [](const LegModel& leg, const Eigen::VectorXd& q, const Eigen::Vector3d& gravity) {
            LegKinematics k = leg.MakeKinematics();
            leg.Compute(q, k, gravity);
            return py::make_tuple(Eigen::Vector3d(k.p_WF), Eigen::MatrixXd(k.J_WF), Eigen::VectorXd(k.g));
          },
          "q"_a, "gravity"_a = kDefaultGravity, R"doc(Forward kinematics and gravity torques at joint angles q.

Parameters
----------
q : (n,) array
    Joint angles, rad.
gravity : (3,) array, default [0, 0, -9.81]
    The gravity vector in the base frame (the world's, as a tilted base
    sees it), m/s^2: the gravity torques g are those it causes.

Returns
-------
p_WF : (3,) array
    The foot position, m.
J_WF : (3, n) array
    The foot's linear Jacobian, m/rad.
g : (n,) array
    The leg's gravity torques, N m.
)doc")
      .def(
          "compute_dynamics",
          [](const LegModel& leg, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
             const Eigen::Vector3d& gravity) {
            LegKinematics k = leg.MakeKinematics();
            leg.ComputeDynamics(q, qd, qdd, gravity, k);
            return Eigen::VectorXd(k.h);
          },
          "q"_a, "qd"_a, "qdd"_a, "gravity"_a = kDefaultGravity,
          R"doc(The torques the leg's own motion needs: h = M(q) qdd + c(q, qd) + g(q).

Raises ValueError for a moving leg whose model has no inertias
(`has_inertia` is False).

Parameters
----------
q : (n,) array
    Joint angles, rad.
qd : (n,) array
    Joint velocities, rad/s.
qdd : (n,) array
    Joint accelerations, rad/s^2.
gravity : (3,) array, default [0, 0, -9.81]
    The gravity vector in the base frame, m/s^2, for g(q).

Returns
-------
(n,) array
    h, N m, with no contact force.
)doc")
      .def(
          "inverse_kinematics",
          [](const LegModel& leg, const Eigen::Vector3d& p) {
            const IkResult ik = leg.InverseKinematics(p);
            if (!ik.ok()) throw std::invalid_argument(ik.message);
            return ik.q;
          },
          "p_WF"_a, R"doc(Joint angles that put the foot at p_WF, within the joint limits.

Raises ValueError saying why there are none (out of reach, limits).

Parameters
----------
p_WF : (3,) array
    The foot position in the base frame, m.

Returns
-------
(n,) array
    Joint angles, rad.
)doc");
}

void BindLegTypes(py::module_& m) {
  py::class_<HyQLeg, LegModel, std::shared_ptr<HyQLeg>>(m, "HyQLeg", R"doc(One of HyQ's legs, analytic kinematics.

Parameters
----------
leg : str
    "LF", "RF", "LH" or "RH".
torque_limits : (3,) array, default [50, 100, 100]
    Symmetric joint-torque limits (HAA, HFE, KFE), N m.
)doc")
      .def(py::init([](const std::string& leg, const Eigen::Vector3d& tau) {
             return std::make_shared<HyQLeg>(ParseHyQLeg(leg), tau);
           }),
           "leg"_a, "torque_limits"_a = HyQDefaultTorqueLimits());
  py::class_<CallbackLeg, LegModel, std::shared_ptr<CallbackLeg>>(m, "CallbackLeg",
                                                                  R"doc(A leg given by Python functions of q.

The IK is numerical (damped least squares within the joint limits).

Parameters
----------
name : str
    The leg's name.
foot_position : callable
    q -> (3,) foot position, m.
foot_jacobian : callable
    q -> (3, n) linear Jacobian, m/rad.
q_min, q_max : (n,) array
    Joint limits, rad.
tau_min, tau_max : (n,) array
    Joint-torque limits, N m.
gravity_torques : callable, optional
    (q, gravity) -> (n,) gravity torques g(q) under the gravity vector
    gravity (base frame, m/s^2), N m (zero when not given).
inertial_torques : callable, optional
    (q, qd, qdd) -> (n,) M(q) qdd + c(q, qd), N m (the leg cannot move
    without it).
)doc")
      .def(py::init([](std::string name, CallbackLeg::Position p, CallbackLeg::Jacobian J, Eigen::VectorXd q_min,
                       Eigen::VectorXd q_max, Eigen::VectorXd tau_min, Eigen::VectorXd tau_max,
                       CallbackLeg::GravityTorques g, CallbackLeg::InertialTorques inertial) {
             return std::make_shared<CallbackLeg>(std::move(name), std::move(p), std::move(J), std::move(q_min),
                                                  std::move(q_max), std::move(tau_min), std::move(tau_max),
                                                  std::move(g), std::move(inertial));
           }),
           "name"_a, "foot_position"_a, "foot_jacobian"_a, "q_min"_a, "q_max"_a, "tau_min"_a, "tau_max"_a,
           "gravity_torques"_a = nullptr, "inertial_torques"_a = nullptr);
}

void BindRobot(py::module_& m) {
  py::class_<Robot, std::shared_ptr<Robot>>(m, "Robot", R"doc(A robot: named legs and a mass.

Parameters
----------
name : str
    The robot's name.
legs : list of LegModel
    Its legs (their names must differ).
mass : float
    Total mass, kg.
)doc")
      .def(py::init([](std::string name, const std::vector<std::shared_ptr<LegModel>>& legs, double mass) {
             return std::make_shared<Robot>(
                 std::move(name), std::vector<std::shared_ptr<const LegModel>>(legs.begin(), legs.end()), mass);
           }),
           "name"_a, "legs"_a, "mass"_a)
      .def_property_readonly("name", &Robot::name, "str: the robot's name")
      .def_property_readonly("mass", &Robot::mass, "float: total mass, kg")
      .def_property_readonly(
          "leg_names",
          [](const Robot& r) {
            std::vector<std::string> names;
            for (const auto& leg : r.legs()) names.push_back(leg->name());
            return names;
          },
          "list of str: the legs, in order")
      .def(
          "leg",
          [](const Robot& r, const std::string& name) {
            // The leg shares ownership with the robot's list.
            for (const auto& leg : r.legs()) {
              if (leg->name() == name) return std::const_pointer_cast<LegModel>(leg);
            }
            (void)r.leg(name);  // throws, listing the legs
            return std::shared_ptr<LegModel>();
          },
          "name"_a, R"doc(The leg called `name`; ValueError listing the legs when there is none.

Parameters
----------
name : str
    e.g. "LF".

Returns
-------
LegModel
)doc")
      .def("__repr__", [](const Robot& r) {
        std::string legs;
        for (const auto& leg : r.legs()) legs.append(legs.empty() ? "" : ", ").append(leg->name());
        return "Robot('" + r.name() + "', legs=[" + legs + "], mass=" + std::string(py::repr(py::float_(r.mass()))) +
               ")";
      });
}

}  // namespace

void BindLegs(py::module_& m) {
  BindLegModel(m);
  BindLegTypes(m);
  BindRobot(m);
  m.def(
      "make_hyq", [](const Eigen::Vector3d& tau) { return std::make_shared<Robot>(MakeHyQ(tau)); },
      "torque_limits"_a = HyQDefaultTorqueLimits(), R"doc(HyQ with its analytic legs LF, RF, LH, RH (85 kg).

Parameters
----------
torque_limits : (3,) array, default [50, 100, 100]
    Symmetric joint-torque limits of every leg (HAA, HFE, KFE), N m.

Returns
-------
Robot
)doc");
  m.def(
      "load_urdf_robot",
      [](const std::string& path, const std::string& base, const py::object& feet) {
        std::vector<std::pair<std::string, std::string>> chains;
        if (py::isinstance<py::dict>(feet)) {
          for (const auto& [leg, link] : py::reinterpret_borrow<py::dict>(feet)) {
            chains.emplace_back(py::cast<std::string>(leg), py::cast<std::string>(link));
          }
        } else {
          chains = py::cast<std::vector<std::pair<std::string, std::string>>>(feet);
        }
        return std::make_shared<Robot>(MakeUrdfRobot(UrdfDescription::FromFile(path), base, chains));
      },
      "path"_a, "base_link"_a, "feet"_a, R"doc(A robot from a URDF file, one leg per foot link.

Each leg is the chain from `base_link` to its foot link (KDL kinematics and
dynamics, the URDF's joint and effort limits).

Parameters
----------
path : str
    The URDF file.
base_link : str
    The link the legs hang from (the base frame).
feet : dict or list of pairs
    {leg name: foot link} or [(leg name, foot link), ...].

Returns
-------
Robot
)doc");
}

}  // namespace actpoly::python
