// actpoly: the command-line tool.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "demo.h"

int main(int argc, char** argv) {
  CLI::App app{"actpoly: what a legged robot's motors and contacts can do, as exact polytopes"};
  app.require_subcommand(1);
  std::string figure = "hyq_demo.png";
  std::string backend = "dd";
  CLI::App* demo = app.add_subcommand("demo", "the built-in HyQ stance: a table and the regions figure");
  demo->add_option("-o,--plot", figure, "the figure to write (.png or .svg)");
  demo->add_option("--backend", backend, "the conversion backend (dd, cdd_exact, qhull, ...)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (demo->parsed()) return actpoly::cli::RunDemo(figure, backend, std::cout);
  } catch (const std::invalid_argument& e) {
    std::cerr << "actpoly: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "actpoly: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
