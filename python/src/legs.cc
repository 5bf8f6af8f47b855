// Leg models and robots.

#include "bindings.h"

#include "actpoly/legs/callback_leg.h"
#include "actpoly/legs/hyq.h"
#include "actpoly/legs/robot.h"
#include "actpoly/legs/urdf_leg.h"

namespace actpoly::python {
namespace {

HyQLegName ParseHyQLeg(const std::string& name) {
  for (const HyQLegName leg : {HyQLegName::kLF, HyQLegName::kRF, HyQLegName::kLH, HyQLegName::kRH}) {
    if (ToString(leg) == name) return leg;
  }
  throw std::invalid_argument("leg \"" + name + "\": expected LF, RF, LH or RH");
}

}  // namespace

void BindLegs(py::module_& m) {
  py::class_<LegModel, std::shared_ptr<LegModel>>(m, "LegModel")
      .def_property_readonly("name", &LegModel::name)
      .def_property_readonly("num_joints", &LegModel::num_joints)
      .def_property_readonly("q_min", &LegModel::q_min)
      .def_property_readonly("q_max", &LegModel::q_max)
      .def_property_readonly("tau_min", &LegModel::tau_min)
      .def_property_readonly("tau_max", &LegModel::tau_max)
      .def(
          "compute",
          [](const LegModel& leg, const Eigen::VectorXd& q) {
            LegKinematics k = leg.MakeKinematics();
            leg.Compute(q, k);
            return py::make_tuple(Eigen::Vector3d(k.p_WF), Eigen::MatrixXd(k.J_WF), Eigen::VectorXd(k.g));
          },
          "q"_a, "(p_WF, J_WF, g) at q")
      .def(
          "compute_dynamics",
          [](const LegModel& leg, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
            LegKinematics k = leg.MakeKinematics();
            leg.ComputeDynamics(q, qd, qdd, k);
            return Eigen::VectorXd(k.h);
          },
          "q"_a, "qd"_a, "qdd"_a,
          "h = M(q) qdd + c(q, qd) + g(q) (N m): the joint torques the leg's motion needs without contact forces; "
          "ValueError for a moving leg whose model has no inertias")
      .def_property_readonly("has_inertia", &LegModel::has_inertia)
      .def(
          "inverse_kinematics",
          [](const LegModel& leg, const Eigen::Vector3d& p) {
            const IkResult ik = leg.InverseKinematics(p);
            if (!ik.ok()) throw std::invalid_argument(ik.message);
            return ik.q;
          },
          "p_WF"_a, "joint angles within the limits; ValueError saying why there are none");
  py::class_<HyQLeg, LegModel, std::shared_ptr<HyQLeg>>(m, "HyQLeg")
      .def(py::init([](const std::string& leg, const Eigen::Vector3d& tau) {
             return std::make_shared<HyQLeg>(ParseHyQLeg(leg), tau);
           }),
           "leg"_a, "tau_limit"_a = HyQDefaultTorqueLimits());
  py::class_<CallbackLeg, LegModel, std::shared_ptr<CallbackLeg>>(m, "CallbackLeg",
                                                                  "a leg given by Python functions p(q), J(q), g(q)")
      .def(py::init([](std::string name, CallbackLeg::Position p, CallbackLeg::Jacobian J, Eigen::VectorXd q_min,
                       Eigen::VectorXd q_max, Eigen::VectorXd tau_min, Eigen::VectorXd tau_max,
                       CallbackLeg::Torques g) {
             return std::make_shared<CallbackLeg>(std::move(name), std::move(p), std::move(J), std::move(q_min),
                                                  std::move(q_max), std::move(tau_min), std::move(tau_max),
                                                  std::move(g));
           }),
           "name"_a, "foot_position"_a, "foot_jacobian"_a, "q_min"_a, "q_max"_a, "tau_min"_a, "tau_max"_a,
           "gravity_torques"_a = nullptr);
  py::class_<Robot, std::shared_ptr<Robot>>(m, "Robot")
      .def(py::init([](std::string name, const std::vector<std::shared_ptr<LegModel>>& legs, double mass) {
             return std::make_shared<Robot>(std::move(name),
                                            std::vector<std::shared_ptr<const LegModel>>(legs.begin(), legs.end()),
                                            mass);
           }),
           "name"_a, "legs"_a, "mass"_a)
      .def_property_readonly("name", &Robot::name)
      .def_property_readonly("mass", &Robot::mass)
      .def_property_readonly("leg_names", [](const Robot& r) {
        std::vector<std::string> names;
        for (const auto& leg : r.legs()) names.push_back(leg->name());
        return names;
      })
      .def("leg", [](const Robot& r, const std::string& name) {
        // The leg shares ownership with the robot's list.
        for (const auto& leg : r.legs()) {
          if (leg->name() == name) return std::const_pointer_cast<LegModel>(leg);
        }
        (void)r.leg(name);  // throws, listing the legs
        return std::shared_ptr<LegModel>();
      });
  m.def("make_hyq", [](const Eigen::Vector3d& tau) { return std::make_shared<Robot>(MakeHyQ(tau)); },
        "tau_limit"_a = HyQDefaultTorqueLimits());
  m.def(
      "load_urdf_robot",
      [](const std::string& path, const std::string& base, const std::vector<std::pair<std::string, std::string>>& feet,
         bool gravity) {
        UrdfLegOptions options;
        if (!gravity) options.gravity.setZero();
        return std::make_shared<Robot>(MakeUrdfRobot(UrdfDescription::FromFile(path), base, feet, options));
      },
      "path"_a, "base_link"_a, "feet"_a, "leg_gravity"_a = true, "feet: a list of (leg name, foot link)");
}

}  // namespace actpoly::python
