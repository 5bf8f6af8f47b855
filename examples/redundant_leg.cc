// A robot with redundant legs: HyQ with an ankle joint (robots/hyq_ankle.urdf,
// 4 joints per leg). Its force polytopes are not parallelepipeds, so the
// vertex mapping does not apply: the exact vertices come from Chiacchio's
// method and from the H-rep, which must agree, while the pseudo-inverse
// route of the Python reference gives a superset. Returns 0 when they do.
#include <iostream>

#include "actpoly/legs/urdf_leg.h"
#include "actpoly/wrench/actuation_polytope.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/wrench_polytopes.h"
using namespace actpoly;

int main(int argc, char** argv) {
  const std::string robots = argc > 1 ? argv[1] : "robots";
  const Robot robot = MakeUrdfRobot(UrdfDescription::FromFile(robots + "/hyq_ankle.urdf"), "trunk",
                                    {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}});
  const auto dd = MakeBackend("dd");
  const std::vector<RobotContact> contacts =
      MakeRobotContacts(robot, {{"LF", {0.35, 0.25, -0.55}}, {"RF", {0.35, -0.25, -0.55}},
                                {"LH", {-0.35, 0.25, -0.55}}, {"RH", {-0.35, -0.25, -0.55}}},
                        FrictionCone{}, kDefaultGravity);
  bool agree = true;
  for (const RobotContact& c : contacts) {
    const LegModel& leg = robot.leg(c.contact.name);
    const auto& k = c.kinematics;
    const ActuationPolytope exact =
        ComputeActuationPolytope(k.J_WF, k.g, leg.tau_min(), leg.tau_max(), ActuationMethod::kChiacchio, *dd);
    const ActuationPolytope hrep =
        ComputeActuationPolytope(k.J_WF, k.g, leg.tau_min(), leg.tau_max(), ActuationMethod::kHRep, *dd);
    const ActuationPolytope superset =
        ComputeActuationPolytope(k.J_WF, k.g, leg.tau_min(), leg.tau_max(), ActuationMethod::kPseudoInverse, *dd);
    const int n_exact = exact.polytope.v_rep->num_vertices();
    bool same = n_exact == hrep.polytope.v_rep->num_vertices();
    bool contained = true;
    for (Eigen::Index j = 0; j < n_exact; ++j) {
      same = same && hrep.polytope.h_rep->Contains(exact.polytope.v_rep->vertices().col(j), 1e-6);
      contained = contained && superset.polytope.h_rep->Contains(exact.polytope.v_rep->vertices().col(j), 1e-6);
    }
    std::cout << c.contact.name << ": q = " << c.q.transpose() << "; P has " << n_exact << " vertices (Chiacchio), "
              << hrep.polytope.v_rep->num_vertices() << " (H-rep), pseudo-inverse superset "
              << superset.polytope.v_rep->num_vertices() << (same && contained ? "" : "  MISMATCH") << "\n";
    agree = agree && same && contained;
  }
  const Stance stance(Contacts(contacts), Eigen::Vector3d::Zero(), *dd);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd);
  std::cout << "FWP: " << ToString(fwp.status) << ", " << (fwp.succeeded() ? fwp.h_rep->num_inequalities() : 0)
            << " facets\n";
  return agree && fwp.succeeded() ? 0 : 1;
}
