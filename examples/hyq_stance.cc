// The README's example: HyQ on four feet, its FWP, and one CoM query.
#include <iostream>

#include "actpoly/legs/hyq.h"
#include "actpoly/wrench/feasibility.h"
#include "actpoly/wrench/robot_stance.h"
#include "actpoly/wrench/wrench_polytopes.h"
using namespace actpoly;

int main() {
  const auto dd = MakeBackend("dd");
  const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());  // 50/100/100 N·m
  const std::vector<FootContact> feet = {{"LF", {0.35, 0.25, -0.55}}, {"RF", {0.35, -0.25, -0.55}},
                                         {"LH", {-0.35, 0.25, -0.55}}, {"RH", {-0.35, -0.25, -0.55}}};
  const Stance stance(Contacts(MakeRobotContacts(hyq, feet, FrictionCone{}, kDefaultGravity)), Eigen::Vector3d::Zero(), *dd);
  const Conversion fwp = ComputeFWP(stance, SumMethod::kStructured, *dd);  // exact facets
  const Wrench w = RequiredWrench(hyq.mass(), Eigen::Vector3d(0.1, 0.0, 0.0), stance.p_WO());
  std::cout << fwp.h_rep->Contains(w, 1e-9) << " " << Margin(*fwp.h_rep, w).margin << " N\n";
  return fwp.succeeded() && fwp.h_rep->Contains(w, 1e-9) ? 0 : 1;
}
