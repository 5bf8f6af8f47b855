#include "analyze.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "actpoly/backends/backend.h"
#include "actpoly/plot/force_polytope_plot.h"
#include "actpoly/plot/region_plot.h"
#include "actpoly/scenario/analysis.h"
#include "output_files.h"
#include "progress.h"

namespace actpoly::cli {
namespace {

Scenario Load(const AnalyzeRequest& request) {
  Scenario scenario = LoadScenario(request.scenario);
  if (request.backend) {
    (void)MakeBackend(*request.backend);  // throws, listing the known ones
    scenario.backend = *request.backend;
  }
  return scenario;
}

std::string Row(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Row(const char* format, ...) {
  char line[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  return line;
}

// "?" where the H-rep does not answer (the FWP failed, or the wrench is
// within its accuracy of the boundary).
const char* YesNo(const std::optional<bool>& answer) { return !answer ? "?" : *answer ? "yes" : "no"; }

void PrintQueries(const Analysis& analysis, std::ostream& out) {
  if (!analysis.wrench_queries.empty()) {
    out << "wrench [f; m about o] [N, N m]                              FWP   LP    margin [N]\n";
    for (const WrenchQueryResult& q : analysis.wrench_queries) {
      out << Row("(%7.1f %7.1f %7.1f %7.1f %7.1f %7.1f)  %-5s %-5s %10.2f\n", q.wrench[0], q.wrench[1], q.wrench[2],
                 q.wrench[3], q.wrench[4], q.wrench[5], YesNo(q.feasible), q.lp_feasible ? "yes" : "no", q.margin);
    }
  }
  if (!analysis.com_queries.empty()) {
    out << "CoM [m]                      FWP   LP    margin [N]\n";
    for (const ComQueryResult& q : analysis.com_queries) {
      out << Row("(%7.3f %7.3f %7.3f)    %-5s %-5s %10.2f\n", q.com[0], q.com[1], q.com[2], YesNo(q.answer.feasible),
                 q.answer.lp_feasible ? "yes" : "no", q.answer.margin);
    }
  }
  if (analysis.stance_optimum && !std::isfinite(analysis.stance_optimum->margin)) {
    const StanceOptimum& o = *analysis.stance_optimum;
    out << Row("infeasible everywhere searched: no CoM within the search box can stand (%d evaluations, %d rejected)\n",
               o.evaluations, o.rejected);
  } else if (analysis.stance_optimum) {
    const StanceOptimum& o = *analysis.stance_optimum;
    out << Row("best CoM (%.3f %.3f %.3f) m: margin %.2f N (from %.2f N at the start), %d evaluations, NLopt %s\n",
               o.p_WCoM[0], o.p_WCoM[1], o.p_WCoM[2], o.margin, o.initial_margin, o.evaluations,
               o.nlopt_status.c_str());
  }
}

// Both routes must give the same answer where both answer: an H-rep
// membership and the LP.
bool QueriesAgree(const Analysis& analysis) {
  auto agrees = [](const WrenchQueryResult& q) { return !q.feasible || *q.feasible == q.lp_feasible; };
  bool agree = true;
  for (const WrenchQueryResult& q : analysis.wrench_queries) agree = agree && agrees(q);
  for (const ComQueryResult& q : analysis.com_queries) agree = agree && agrees(q.answer);
  return agree;
}

void DrawRegions(const Analysis& analysis, const Scenario& scenario, const std::string& path) {
  if (!analysis.feasible_region) {
    throw std::invalid_argument(scenario.source + ": --plot needs the regions: set queries.feasible_region");
  }
  RegionPlot plot;
  plot.title =
      "feasible, support and actuation regions of the CoM (z = " + Row("%.3f", *scenario.queries.region_height) + " m)";
  const std::pair<std::string, const Region*> regions[] = {{"support", &*analysis.support_region},
                                                            {"actuation", &*analysis.actuation_region},
                                                            {"feasible", &*analysis.feasible_region}};
  for (const auto& [kind, region] : regions) {
    if (region->status == Region::Status::kOk) {
      plot.regions.push_back({kind + " region", region->vertices, RegionColour(kind)});
    }
  }
  plot.feet.resize(2, analysis.stance.num_contacts());
  for (int i = 0; i < analysis.stance.num_contacts(); ++i) {
    plot.feet.col(i) = analysis.stance.contacts()[i].p_WC.head<2>();
    plot.foot_names.push_back(analysis.stance.contacts()[i].name);
  }
  plot.com = scenario.com.head<2>();
  plot.com_label = "CoM";
  DrawRegionPlot(plot, path);
}

// PREFIX<leg>.png for each contact with a nonempty feasible force set.
// One figure per contact, named after its leg, which must then be a plain
// name: it becomes part of a file name.
std::vector<std::string> DrawForces(const Analysis& analysis, const std::string& prefix, OutputFiles& files) {
  std::vector<std::string> written;
  for (const ContactSets& c : analysis.stance.contacts()) {
    if (c.feasible.status != ConversionStatus::kOk) continue;
    const bool plain = !c.name.empty() && std::all_of(c.name.begin(), c.name.end(), [](unsigned char ch) {
      return std::isalnum(ch) || ch == '_' || ch == '-';
    });
    if (!plain) {
      throw std::invalid_argument("--plot-forces: leg '" + c.name +
                                  "' cannot name a file (letters, digits, '_' and '-' only)");
    }
    ForcePolytopePlot plot;
    plot.title = c.name + ": feasible contact forces F = P ∩ C";
    plot.vertices = c.feasible.v_rep->vertices();
    plot.facets = c.feasible.incidence.facet_vertices;
    plot.cone_edges = c.cone_edges;
    written.push_back(prefix + c.name + ".png");
    DrawForcePolytopePlot(plot, files.Add(written.back(), "--plot-forces"));
  }
  return written;
}

}  // namespace

int RunAnalyze(const AnalyzeRequest& request, std::ostream& out) {
  const Scenario scenario = Load(request);
  const Analysis analysis = Analyze(scenario, ProgressLine(request.quiet, request.progress, "queries"));
  const std::string json = AnalysisJson(analysis);  // complete before anything is written
  OutputFiles files(request.scenario);
  if (!request.plot.empty()) DrawRegions(analysis, scenario, files.Add(request.plot, "--plot"));
  const std::vector<std::string> force_plots =
      request.force_plots.empty() ? std::vector<std::string>() : DrawForces(analysis, request.force_plots, files);
  if (!request.result.empty()) files.Write(request.result, "the result file", json);
  files.Commit();
  out << scenario.source << ": " << analysis.stance.num_contacts() << " contacts, backend " << analysis.backend << "\n"
      << Row("AWP %s, %d facets (%.0f us); FWP %s, %d facets (%.0f us); CWC %s, %d facets (%.0f us)\n",
             std::string(ToString(analysis.awp.status)).c_str(),
             analysis.awp.succeeded() ? analysis.awp.h_rep->num_inequalities() : 0, analysis.timings_us.at("awp"),
             std::string(ToString(analysis.fwp.status)).c_str(),
             analysis.fwp.succeeded() ? analysis.fwp.h_rep->num_inequalities() : 0, analysis.timings_us.at("fwp"),
             std::string(ToString(analysis.cwc.status)).c_str(),
             analysis.cwc.succeeded() ? analysis.cwc.h_rep->num_inequalities() : 0, analysis.timings_us.at("cwc"));
  PrintQueries(analysis, out);
  if (analysis.feasible_region) {
    out << Row("regions: feasible %.4f m^2, support %.4f m^2, actuation %.4f m^2\n", analysis.feasible_region->area,
               analysis.support_region->area, analysis.actuation_region->area);
  }
  if (!request.result.empty()) out << "result: " << request.result << "\n";
  if (!request.plot.empty()) out << "figure: " << request.plot << "\n";
  for (const std::string& path : force_plots) out << "force polytope figure: " << path << "\n";
  if (!QueriesAgree(analysis)) {
    out << "INTERNAL ERROR: the H-rep and the lifted LP disagree on a query (see FWP vs LP)\n";
    return 1;
  }
  return 0;
}

int RunCheck(const AnalyzeRequest& request, std::ostream& out) {
  Scenario scenario = Load(request);
  scenario.queries.region_height.reset();  // the queries only
  if (scenario.queries.wrenches.empty() && scenario.queries.com_positions.empty() &&
      !scenario.queries.optimise_stance) {
    throw std::invalid_argument(scenario.source + ": queries: no wrenches, com_positions or optimise_stance to check");
  }
  const Analysis analysis = Analyze(scenario, ProgressLine(request.quiet, request.progress, "queries"));
  PrintQueries(analysis, out);
  return QueriesAgree(analysis) ? 0 : 1;
}

}  // namespace actpoly::cli
