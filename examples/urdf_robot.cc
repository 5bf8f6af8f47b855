// A robot from a URDF: the Solo-12-like quadruped of robots/, its stance,
// wrench polytopes and the margins of its CoM over the feet, with and
// without the legs' own weight (a small robot's legs weigh half of it). Here
// friction limits the FWP's margin; the legs' weight shows in the AWP's.
#include <iostream>

#include "actpoly/legs/urdf_leg.h"
#include "actpoly/wrench/feasibility.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/wrench_polytopes.h"
using namespace actpoly;

int main(int argc, char** argv) {
  const std::string robots = argc > 1 ? argv[1] : "robots";
  const Robot solo = MakeUrdfRobot(UrdfDescription::FromFile(robots + "/solo12_like.urdf"), "base_link",
                                   {{"FL", "FL_FOOT"}, {"FR", "FR_FOOT"}, {"HL", "HL_FOOT"}, {"HR", "HR_FOOT"}});
  const std::vector<FootContact> feet = {{"FL", {0.19, 0.15, -0.22}}, {"FR", {0.19, -0.15, -0.22}},
                                         {"HL", {-0.19, 0.15, -0.22}}, {"HR", {-0.19, -0.15, -0.22}}};
  const auto dd = MakeBackend("dd");
  FrictionCone friction;
  friction.mu = 0.6;
  const Wrench w = RequiredWrench(solo.mass(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  std::cout << solo.name() << ": " << solo.mass() << " kg, 2.7 N·m joints\n";
  bool ok = true;
  for (const bool leg_gravity : {false, true}) {
    const Stance stance(Contacts(MakeRobotContacts(solo, feet, friction, LegGravity(leg_gravity, kDefaultGravity))), Eigen::Vector3d::Zero(), *dd);
    const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd);
    const Conversion awp = ComputeAWP(stance, SumMethod::kZonotope, *dd);
    const bool feasible = fwp.succeeded() && fwp.h_rep->Contains(w, 1e-9);
    std::cout << (leg_gravity ? "with" : "without") << " leg gravity: AWP " << awp.h_rep->num_inequalities()
              << " facets, FWP " << fwp.h_rep->num_inequalities() << " facets, CoM at the centre "
              << (feasible ? "feasible" : "infeasible") << ", margin " << Margin(*fwp.h_rep, w).margin
              << " N (in the AWP: " << Margin(*awp.h_rep, w).margin << " N)\n";
    ok = ok && feasible && ContainsLifted(stance, w).feasible == feasible;
  }
  return ok ? 0 : 1;
}
