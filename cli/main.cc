// actpoly: the command-line tool.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "actpoly/plot/scene_view.h"
#include "analyze.h"
#include "demo.h"
#include "force_map.h"
#include "sample.h"
#include "trajectory.h"
#include "view.h"

int main(int argc, char** argv) {
  CLI::App app{"actpoly: what a legged robot's motors and contacts can do, as exact polytopes"};
  app.require_subcommand(1);

  std::string figure = "hyq_demo.png";
  std::string demo_backend = "dd";
  CLI::App* demo = app.add_subcommand("demo", "the built-in HyQ stance: a table and the regions figure");
  demo->add_option("-o,--plot", figure, "the figure to write (.png or .svg)");
  demo->add_option("--backend", demo_backend, "the conversion backend (dd, cdd_exact, qhull, cgal, ...)");

  actpoly::cli::AnalyzeRequest request;
  CLI::App* analyze = app.add_subcommand("analyze", "polytopes, queries and regions of a scenario file, as JSON");
  CLI::App* check = app.add_subcommand("check", "the queries of a scenario file, as a table");
  for (CLI::App* command : {analyze, check}) {
    command->add_option("scenario", request.scenario, "the scenario (docs/scenario.md)")->required();
    command->add_option("--backend", request.backend, "overrides the scenario's backend");
    command->add_flag("--quiet", request.quiet, "no progress line on stderr");
    command->add_flag("--progress", request.progress, "a progress line even when stderr is not a terminal");
  }
  analyze->add_option("-o,--output", request.result, "RESULT.json to write");
  analyze->add_option("--plot", request.plot, "the regions figure to write (.png or .svg)");
  analyze->add_option("--plot-forces", request.force_plots,
                      "per-leg force polytope figures, written to PREFIX<leg>.png");
  actpoly::cli::TrajectoryRequest motion;
  CLI::App* trajectory = app.add_subcommand("trajectory", "a motion checked sample by sample, as JSON");
  trajectory->add_option("trajectory", motion.trajectory, "the trajectory (docs/trajectory.md)")->required();
  trajectory->add_option("-o,--output", motion.result, "RESULT.json to write");
  trajectory->add_option("--plot", motion.plot, "the margin figure to write (.png or .svg)");
  trajectory->add_option("--top-view", motion.top_view,
                         "the CoM path over each support phase's feasible region, from above (.png or .svg)");
  trajectory->add_flag("--exact", motion.exact,
                       "also each sample's exact FWP margin (the FWP reused while the stance stays)");
  trajectory->add_flag("--quiet", motion.quiet, "no progress line on stderr");
  trajectory->add_flag("--progress", motion.progress, "a progress line even when stderr is not a terminal");
  actpoly::cli::SampleRequest sampling;
  CLI::App* sample = app.add_subcommand("sample", "stances drawn from a spec's distribution, labelled, as HDF5");
  sample->add_option("spec", sampling.spec, "the sampling spec (docs/scale.md)")->required();
  sample->add_option("-o,--output", sampling.output, "the HDF5 file to write")->required();
  sample->add_option("--count", sampling.count, "how many stances (overrides the spec's count)");
  sample->add_option("--seed", sampling.seed, "the distribution's seed (overrides the spec's)");
  sample->add_option("--first", sampling.first, "the first stance's index (a shard's start)");
  sample->add_option("--threads", sampling.threads, "threads to label on (1: serial)");
  sample->add_flag("--quiet", sampling.quiet, "no progress line on stderr");
  sample->add_flag("--progress", sampling.progress, "a progress line even when stderr is not a terminal");
  actpoly::cli::ViewRequest viewing{"", "", actpoly::kDebianThreeJsDir};
  CLI::App* view = app.add_subcommand("view", "a scenario drawn in 3-D as one self-contained HTML page");
  view->add_option("file", viewing.scenario, "the scenario or trajectory (docs/scenario.md, docs/trajectory.md)")
      ->required();
  view->add_option("-o,--output", viewing.page, "the HTML page to write")->required();
  view->add_option("--three-js", viewing.three_js, "the folder with three.min.js (Debian's libjs-three by default)");
  actpoly::cli::ForceMapRequest mapping;
  CLI::App* force_map =
      app.add_subcommand("force-map", "a leg's largest normal force and the stance margin over its foot positions");
  force_map->add_option("scenario", mapping.scenario, "the stance (docs/scenario.md), with a robot")->required();
  force_map->add_option("--leg", mapping.leg, "the leg whose foot moves")->required();
  force_map->add_option("-o,--output", mapping.force, "its largest normal force, as a heat map (.png or .svg)")
      ->required();
  force_map->add_option("--margin", mapping.margin, "the stance margin, as a heat map (.png or .svg)");
  force_map->add_option("--half-width", mapping.half_width, "m, of the grid around the foot (default 0.25)");
  force_map->add_option("--cells", mapping.cells, "per side (default 61)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (demo->parsed()) return actpoly::cli::RunDemo(figure, demo_backend, std::cout);
    if (analyze->parsed()) return actpoly::cli::RunAnalyze(request, std::cout);
    if (check->parsed()) return actpoly::cli::RunCheck(request, std::cout);
    if (trajectory->parsed()) return actpoly::cli::RunTrajectory(motion, std::cout);
    if (sample->parsed()) return actpoly::cli::RunSample(sampling, std::cout);
    if (view->parsed()) return actpoly::cli::RunView(viewing, std::cout);
    if (force_map->parsed()) return actpoly::cli::RunForceMap(mapping, std::cout);
  } catch (const std::invalid_argument& e) {
    std::cerr << "actpoly: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "actpoly: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
