// Uses an installed actpoly: HyQ from its shipped URDF, on four feet, and
// whether the robot can hold its CoM over the middle of the feet.
#include <actpoly/backends/backend.h>
#include <actpoly/legs/urdf_leg.h>
#include <actpoly/wrench/feasibility.h>
#include <actpoly/wrench/robot_stance.h>
#include <actpoly/wrench/wrench_polytopes.h>

#include <iostream>

int main() {
  using namespace actpoly;
  const Robot hyq = MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                                  {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}});
  const std::vector<FootContact> feet = {{"LF", {0.35, 0.25, -0.55}}, {"RF", {0.35, -0.25, -0.55}},
                                         {"LH", {-0.35, 0.25, -0.55}}, {"RH", {-0.35, -0.25, -0.55}}};
  const auto backend = MakeBackend("dd");
  const Stance stance(Contacts(MakeRobotContacts(hyq, feet, FrictionCone{}, kDefaultGravity)), Eigen::Vector3d::Zero(), *backend);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *backend);
  const Wrench w = RequiredWrench(hyq.mass(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const bool feasible = fwp.succeeded() && fwp.h_rep->Contains(w, 1e-9);
  std::cout << "FWP: " << (fwp.succeeded() ? fwp.h_rep->num_inequalities() : 0) << " facets; CoM at the centre "
            << (feasible ? "feasible" : "infeasible") << "\n";
  return fwp.succeeded() && feasible && ContainsLifted(stance, w).feasible ? 0 : 1;
}
