#include "bench_robots.h"

#include "actpoly/legs/hyq.h"
#include "actpoly/legs/urdf_leg.h"

namespace actpoly::bench {

const Robot& BenchRobot(const std::string& name) {
  static const Robot hyq = MakeHyQ(HyQDefaultTorqueLimits());
  static const Robot urdf =
      MakeUrdfRobot(UrdfDescription::FromFile(std::string(ACTPOLY_ROBOTS_DIR) + "/hyq.urdf"), "trunk",
                    {{"LF", "lf_foot"}, {"RF", "rf_foot"}, {"LH", "lh_foot"}, {"RH", "rh_foot"}});
  return name == "hyq" ? hyq : urdf;
}

}  // namespace actpoly::bench
