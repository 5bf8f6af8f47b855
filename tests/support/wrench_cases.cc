#include "wrench_cases.h"

#include "actpoly/legs/hyq.h"
#include "actpoly/wrench/robot_stance.h"

namespace actpoly::testing {

std::vector<Eigen::Vector3d> HyQFeet() {
  return {{0.32, 0.21, -0.5}, {0.3, -0.2, -0.52}, {-0.31, 0.2, -0.49}, {-0.3, -0.22, -0.51}};
}

Stance HyQStance(int legs, const ConversionBackend& backend, const FrictionCone& friction) {
  static const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  const char* names[] = {"LF", "RF", "LH", "RH"};
  std::vector<FootContact> feet;
  for (int i = 0; i < legs; ++i) feet.push_back({names[i], HyQFeet()[i], std::nullopt});
  return Stance(Contacts(MakeRobotContacts(hyq, feet, friction, true)), Eigen::Vector3d::Zero(), backend);
}

}  // namespace actpoly::testing
