// Motions checked sample by sample.

#include "actpoly/motion/trajectory.h"
#include "actpoly/scenario/trajectory_file.h"
#include "bindings.h"

namespace actpoly::python {

void BindMotion(py::module_& m) {
  m.def(
      "check_trajectory",
      [](const Robot& robot, const Eigen::VectorXd& t, const Eigen::Matrix3Xd& com,
         const std::map<std::string, Eigen::Matrix3Xd>& feet, double mass,
         const std::map<std::string, std::vector<bool>>& contact, const FrictionCone& friction,
         bool include_leg_gravity, bool leg_dynamics) {
        const Eigen::Index n = t.size();
        if (com.cols() != n) throw std::invalid_argument("com must be 3 x n, n = len(t) = " + std::to_string(n));
        std::vector<TrajectorySample> samples(static_cast<std::size_t>(n));
        for (Eigen::Index k = 0; k < n; ++k) {
          TrajectorySample& s = samples[static_cast<std::size_t>(k)];
          s.t = t[k];
          s.p_WCoM = com.col(k);
          for (const auto& [leg, positions] : feet) {
            if (positions.cols() != n) throw std::invalid_argument("feet['" + leg + "'] must be 3 x n");
            const auto down = contact.find(leg);
            if (down != contact.end() && static_cast<Eigen::Index>(down->second.size()) != n) {
              throw std::invalid_argument("contact['" + leg + "'] must have n entries");
            }
            if (down == contact.end() || down->second[static_cast<std::size_t>(k)]) s.feet.emplace_back(leg, positions.col(k));
          }
        }
        TrajectoryOptions options;
        options.mass = mass;
        options.friction = friction;
        options.include_leg_gravity = include_leg_gravity;
        options.leg_dynamics = leg_dynamics;
        const TrajectoryVerdict verdict = CheckTrajectory(robot, samples, options);
        Eigen::VectorXd margin(n);
        std::vector<bool> feasible;
        std::vector<std::string> binding, reason;
        for (Eigen::Index k = 0; k < n; ++k) {
          const SampleVerdict& s = verdict.samples[static_cast<std::size_t>(k)];
          margin[k] = s.margin;
          feasible.push_back(s.feasible);
          binding.push_back(s.binding);
          reason.push_back(s.reason);
        }
        return py::dict("t"_a = t, "feasible"_a = py::array(py::cast(feasible)), "margin"_a = margin,
                        "binding"_a = binding, "reason"_a = reason,
                        "first_infeasible"_a = verdict.first_infeasible ? py::object(py::float_(*verdict.first_infeasible))
                                                                        : py::object(py::none()),
                        "first_reason"_a = verdict.first_reason, "min_margin"_a = verdict.min_margin,
                        "min_margin_time"_a = verdict.min_margin_time);
      },
      "robot"_a, "t"_a, "com"_a, "feet"_a, "mass"_a, "contact"_a = std::map<std::string, std::vector<bool>>{},
      "friction"_a = FrictionCone{}, "include_leg_gravity"_a = true, "leg_dynamics"_a = true,
      "a motion checked sample by sample (docs/trajectory.md): t (n,) s, com (3, n) m in the world frame, feet "
      "{leg: (3, n) world positions}, contact {leg: (n,) bools, default all True}; the base at the origin. Returns "
      "a dict of numpy arrays: feasible, margin (N, -inf where no forces make the wrench), binding and reason per "
      "sample, and first_infeasible, first_reason, min_margin, min_margin_time");
  m.def(
      "check_trajectory_file_json",
      [](const std::string& path) {
        const TrajectoryFile file = LoadTrajectory(path);
        return TrajectoryVerdictJson(file, CheckTrajectory(*file.robot, file.samples, file.options));
      },
      "path"_a);
}

}  // namespace actpoly::python
