#include <cmath>

#include "actpoly/scenario/trajectory_file.h"
#include "eigen_json.h"

namespace actpoly {

using internal::Json;
using internal::JsonList;

std::string TrajectoryVerdictJson(const TrajectoryFile& file, const TrajectoryVerdict& verdict) {
  const auto number = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
  Json samples = Json::array();
  for (const SampleVerdict& s : verdict.samples) {
    Json contacts = Json::array();
    for (std::size_t i = 0; i < s.contacts.size(); ++i) {
      Json contact{{"leg", s.contacts[i]}};
      if (i < s.q.size()) contact["joint_positions"] = JsonList(s.q[i]), contact["joint_speeds"] = JsonList(s.qd[i]);
      if (i < s.forces.size()) contact["force"] = JsonList(s.forces[i]), contact["torques"] = JsonList(s.torques[i]);
      contacts.push_back(std::move(contact));
    }
    Json sample{
        {"t", s.t},           {"feasible", s.feasible},         {"margin", number(s.margin)}, {"binding", s.binding},
        {"reason", s.reason}, {"contacts", std::move(contacts)}};
    if (s.exact_margin) sample["exact_margin"] = number(*s.exact_margin);
    samples.push_back(std::move(sample));
  }
  Json intervals = Json::array();
  for (const auto& [first, last] : verdict.infeasible_intervals) intervals.push_back(Json::array({first, last}));
  Json result{{"trajectory", file.source},
              {"robot", file.robot->name()},
              {"mass", file.options.mass},
              {"feasible", !verdict.first_infeasible.has_value()},
              {"first_infeasible", verdict.first_infeasible ? Json(*verdict.first_infeasible) : Json(nullptr)},
              {"first_reason", verdict.first_reason},
              {"min_margin", number(verdict.min_margin)},
              {"min_margin_time", verdict.min_margin_time},
              {"samples_without_margin", verdict.samples_without_margin},
              {"infeasible_intervals", std::move(intervals)},
              {"samples", std::move(samples)}};
  if (file.options.exact_margin) result["fwp_computations"] = verdict.fwp_computations;
  return result.dump(2) + "\n";
}

}  // namespace actpoly
