#include "trajectory.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "actpoly/scenario/trajectory_file.h"
#include "output_files.h"
#include "progress.h"

namespace actpoly::cli {

int RunTrajectory(const TrajectoryRequest& request, std::ostream& out) {
  const TrajectoryFile file = LoadTrajectory(request.trajectory);
  const TrajectoryVerdict verdict = CheckTrajectory(*file.robot, file.samples, file.options,
                                                    ProgressLine(request.quiet, request.progress, "samples"));
  const std::string json = TrajectoryVerdictJson(file, verdict);  // complete before anything is written
  OutputFiles files(request.trajectory);
  if (!request.result.empty()) {
    const std::string temporary = files.Add(request.result, "the result file");
    std::ofstream result(temporary);
    if (!result || !(result << json) || !result.flush()) {
      throw std::invalid_argument("cannot write the result file '" + request.result + "'");
    }
  }
  files.Commit();
  out << file.samples.size() << " samples, t = " << file.samples.front().t << " … " << file.samples.back().t
      << " s: ";
  if (verdict.first_infeasible) {
    out << "infeasible from t = " << *verdict.first_infeasible << " s: " << verdict.first_reason << "\n";
  } else {
    out << "feasible throughout\n";
  }
  out << "least margin ";
  if (std::isfinite(verdict.min_margin)) {
    out << verdict.min_margin << " N";
  } else {
    out << "none (no forces make the wrench)";
  }
  out << " at t = " << verdict.min_margin_time << " s\n";
  return 0;
}

}  // namespace actpoly::cli
