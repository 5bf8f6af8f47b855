#include "trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "actpoly/motion/support_phases.h"
#include "actpoly/plot/margin_plot.h"
#include "actpoly/plot/region_plot.h"
#include "actpoly/scenario/trajectory_file.h"
#include "output_files.h"
#include "progress.h"

namespace actpoly::cli {
namespace {

// The margin against time over the gait; each infeasible interval labelled
// with the limit that bound the sample before it (or its own reason).
MarginPlot Plot(const TrajectoryFile& file, const TrajectoryVerdict& verdict) {
  MarginPlot plot;
  plot.title = file.source;
  for (const auto& leg : file.robot->legs()) plot.legs.push_back(leg->name());
  plot.in_contact.assign(plot.legs.size(), {});
  for (std::size_t k = 0; k < verdict.samples.size(); ++k) {
    const SampleVerdict& s = verdict.samples[k];
    plot.t.push_back(s.t);
    plot.margin.push_back(s.margin);
    for (std::size_t l = 0; l < plot.legs.size(); ++l) {
      plot.in_contact[l].push_back(std::find(s.contacts.begin(), s.contacts.end(), plot.legs[l]) != s.contacts.end());
    }
  }
  for (const auto& [first, last] : verdict.infeasible_intervals) {
    std::size_t k = 0;
    while (verdict.samples[k].t != first) ++k;
    const SampleVerdict& s = verdict.samples[k];
    const bool before = k > 0 && verdict.samples[k - 1].feasible && s.binding.empty() && !s.contacts.empty();
    plot.infeasible.push_back({{first, last}, before ? verdict.samples[k - 1].binding : s.reason});
  }
  return plot;
}

// From above: each support phase's feasible region (at its middle sample),
// its feet, and the CoM path coloured by the samples' verdicts.
RegionPlot TopView(const TrajectoryFile& file, const TrajectoryVerdict& verdict) {
  RegionPlot plot;
  plot.title = file.source + ": the CoM over each support phase's region";
  std::vector<Eigen::Vector2d> feet;
  for (const SupportPhase& phase : SupportPhases(*file.robot, file.samples, verdict, file.options)) {
    if (phase.feasible.status == Region::Status::kOk) {
      plot.regions.push_back({plot.regions.empty() ? "feasible region of each support phase" : "",
                              phase.feasible.vertices, RegionColour("feasible")});
    }
    for (Eigen::Index c = 0; c < phase.feet.cols(); ++c) {
      const Eigen::Vector2d p = phase.feet.col(c);
      if (std::find(feet.begin(), feet.end(), p) != feet.end()) continue;
      feet.push_back(p);
      plot.foot_names.push_back(phase.legs[static_cast<std::size_t>(c)]);
    }
  }
  plot.feet.resize(2, static_cast<Eigen::Index>(feet.size()));
  for (std::size_t i = 0; i < feet.size(); ++i) plot.feet.col(static_cast<Eigen::Index>(i)) = feet[i];
  plot.com_path.resize(2, static_cast<Eigen::Index>(file.samples.size()));
  for (std::size_t k = 0; k < file.samples.size(); ++k) {
    plot.com_path.col(static_cast<Eigen::Index>(k)) = file.samples[k].p_WCoM.head<2>();
    plot.com_feasible.push_back(verdict.samples[k].feasible);
  }
  return plot;
}

}  // namespace

int RunTrajectory(const TrajectoryRequest& request, std::ostream& out) {
  TrajectoryFile file = LoadTrajectory(request.trajectory);
  if (request.exact) file.options.exact_margin = true;
  TrajectoryVerdict verdict;
  try {
    verdict = CheckTrajectory(*file.robot, file.samples, file.options,
                              ProgressLine(request.quiet, request.progress, "samples"));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file.source + ": " + e.what());  // a sample the reader could not judge alone
  }
  const std::string json = TrajectoryVerdictJson(file, verdict);  // complete before anything is written
  OutputFiles files(request.trajectory);
  if (!request.plot.empty()) DrawMarginPlot(Plot(file, verdict), files.Add(request.plot, "--plot"));
  if (!request.top_view.empty()) DrawRegionPlot(TopView(file, verdict), files.Add(request.top_view, "--top-view"));
  if (!request.result.empty()) files.Write(request.result, "the result file", json);
  files.Commit();
  out << file.samples.size() << " samples, t = " << file.samples.front().t << " … " << file.samples.back().t << " s: ";
  if (verdict.first_infeasible) {
    out << "infeasible from t = " << *verdict.first_infeasible << " s: " << verdict.first_reason << "\n";
  } else {
    out << "feasible throughout\n";
  }
  out << "least margin ";
  if (std::isfinite(verdict.min_margin)) {
    out << verdict.min_margin << " N at t = " << verdict.min_margin_time << " s";
  } else {
    out << "none";
  }
  if (verdict.samples_without_margin > 0) {
    const auto flying = std::count_if(verdict.samples.begin(), verdict.samples.end(),
                                      [](const SampleVerdict& s) { return s.contacts.empty(); });
    out << " (" << verdict.samples_without_margin << " of " << verdict.samples.size() << " samples without one: ";
    if (flying > 0) out << flying << " in flight";
    if (flying > 0 && flying < verdict.samples_without_margin) out << "; ";
    if (flying < verdict.samples_without_margin) {
      out << verdict.samples_without_margin - flying << " that no forces within the legs' boxes can hold";
    }
    out << ")";
  }
  out << "\n";
  return 0;
}

}  // namespace actpoly::cli
