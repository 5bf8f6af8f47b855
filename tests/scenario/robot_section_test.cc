// The robot section — "robot" and "torque_limits" — as the scenario,
// trajectory and sampling-spec readers all read it (reader_parts.h): every
// accepted form gives the same robot in each file, a motion's margins
// follow the limits given, and each bad form is refused naming the file,
// the JSON path and the value.
#include <gtest/gtest.h>

#include <string>

#include "actpoly/motion/trajectory.h"
#include "actpoly/scenario/sample_spec.h"
#include "actpoly/scenario/scenario.h"
#include "actpoly/scenario/trajectory_file.h"

namespace actpoly {
namespace {

const char* kFeet = R"({"LF": [0.35, 0.25, -0.55], "RF": [0.35, -0.25, -0.55],
                        "LH": [-0.35, 0.25, -0.55], "RH": [-0.35, -0.25, -0.55]})";

std::string Trajectory(const std::string& limits) {
  return R"({"robot": "hyq", )" + limits + R"("samples": [{"t": 0, "com": [0.05, 0.02, 0], "feet": )" + kFeet + "}]}";
}

std::string ScenarioText(const std::string& limits) {
  return R"({"robot": "hyq", )" + limits +
         R"("contacts": [{"leg": "LF", "position": [0.35, 0.25, -0.55]}, {"leg": "RF", "position": [0.35, -0.25, -0.55]},
                         {"leg": "LH", "position": [-0.35, 0.25, -0.55]}]})";
}

std::string SpecText(const std::string& limits) {
  return R"({"robot": "hyq", )" + limits + R"("count": 3, "feet": )" + kFeet + "}";
}

const std::string kList = R"("torque_limits": [30, 60, 60], )";
const std::string kPerLeg =
    R"("torque_limits": {"LF": {"min": [-30, -60, -60], "max": [30, 60, 60]},
                         "RF": {"min": [-30, -60, -60], "max": [30, 60, 60]},
                         "LH": {"min": [-30, -60, -60], "max": [30, 60, 60]},
                         "RH": {"min": [-30, -60, -60], "max": [30, 60, 60]}}, )";

void ExpectLimits(const Robot& robot, const Eigen::Vector3d& tau, const std::string& form) {
  for (const auto& leg : robot.legs()) {
    EXPECT_EQ(leg->tau_max(), tau) << form << " " << leg->name();
    EXPECT_EQ(leg->tau_min(), -tau) << form << " " << leg->name();
  }
}

TEST(RobotSectionTest, EveryFormGivesTheSameRobotInEveryFile) {
  const Eigen::Vector3d tau(30, 60, 60);
  for (const std::string& form : {kList, kPerLeg}) {
    ExpectLimits(*ParseTrajectory(Trajectory(form), "t.json", ".").robot, tau, form);
    ExpectLimits(*ParseScenario(ScenarioText(form), "s.json").robot, tau, form);
    ExpectLimits(*ParseSampleSpec(SpecText(form), "spec.json").robot, tau, form);
  }
  // One leg alone: the others keep the robot's own.
  const TrajectoryFile one = ParseTrajectory(
      Trajectory(R"("torque_limits": {"RH": {"min": [-10, -20, -30], "max": [11, 21, 31]}}, )"), "t.json", ".");
  EXPECT_EQ(one.robot->leg("RH").tau_min(), Eigen::Vector3d(-10, -20, -30));
  EXPECT_EQ(one.robot->leg("RH").tau_max(), Eigen::Vector3d(11, 21, 31));
  EXPECT_EQ(one.robot->leg("LF").tau_max(), Eigen::Vector3d(50, 100, 100));
}

// The limits a trajectory file gives are the ones its motion is checked
// against: the list and the per-leg form give the same margins, and both
// differ from the defaults'.
TEST(RobotSectionTest, AMotionIsCheckedAgainstTheFilesLimitsInEitherForm) {
  double margins[3];
  const std::string forms[3] = {"", kList, kPerLeg};
  for (int k = 0; k < 3; ++k) {
    const TrajectoryFile file = ParseTrajectory(Trajectory(forms[k]), "t.json", ".");
    margins[k] = CheckTrajectory(*file.robot, file.samples, file.options).samples[0].margin;
  }
  EXPECT_EQ(margins[1], margins[2]);
  EXPECT_LT(margins[1], margins[0] - 1.0);  // N: weaker motors, less to spare
}

std::string Refusal(const std::string& text, bool trajectory) {
  try {
    if (trajectory) {
      (void)ParseTrajectory(text, "t.json", ".");
    } else {
      (void)ParseScenario(text, "s.json");
    }
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(RobotSectionTest, BadLimitsAreRefusedNamingThePathAndValue) {
  for (const bool trajectory : {true, false}) {
    const auto text = [&](const std::string& limits) { return trajectory ? Trajectory(limits) : ScenarioText(limits); };
    const std::string file = trajectory ? "t.json: " : "s.json: ";
    EXPECT_NE(Refusal(text(R"("torque_limits": "abc", )"), trajectory).find(file + "torque_limits: must be a list"),
              std::string::npos)
        << Refusal(text(R"("torque_limits": "abc", )"), trajectory);
    EXPECT_NE(Refusal(text(R"("torque_limits": [30, 60], )"), trajectory).find(file + "torque_limits: must have 3"),
              std::string::npos)
        << Refusal(text(R"("torque_limits": [30, 60], )"), trajectory);
    EXPECT_NE(Refusal(text(R"("torque_limits": [30, -60, 60], )"), trajectory).find("must be positive"),
              std::string::npos);
    EXPECT_NE(Refusal(text(R"("torque_limits": {"XX": {"min": [0, 0, 0], "max": [1, 1, 1]}}, )"), trajectory)
                  .find(file + "torque_limits.XX: robot 'hyq' has no leg 'XX'"),
              std::string::npos);
    EXPECT_NE(Refusal(text(R"("torque_limits": {"LF": {"min": [10, 0, 0], "max": [-10, 1, 1]}}, )"), trajectory)
                  .find(file + "torque_limits.LF: min[0] = 10.0 exceeds max[0] = -10.0"),
              std::string::npos);
    EXPECT_NE(Refusal(text(R"("torque_limits": {"LF": {"min": [0, 0], "max": [1, 1, 1]}}, )"), trajectory)
                  .find(file + "torque_limits.LF.min: must have 3"),
              std::string::npos)
        << Refusal(text(R"("torque_limits": {"LF": {"min": [0, 0], "max": [1, 1, 1]}}, )"), trajectory);
  }
}

}  // namespace
}  // namespace actpoly
