#pragma once

#include <string>
#include <utility>
#include <vector>

namespace actpoly {

/** A motion's margin against time, over its gait diagram. */
struct MarginPlot {
  std::string title;
  std::vector<double> t;       ///< sample times (s), increasing
  std::vector<double> margin;  ///< per sample (N); not finite where no forces make the wrench
  /** The gait diagram: per leg, whether its foot is in contact at each sample. */
  std::vector<std::string> legs;
  std::vector<std::vector<bool>> in_contact;
  /** Infeasible intervals [first, last] (s), each with its binding limit. */
  std::vector<std::pair<std::pair<double, double>, std::string>> infeasible;
  int width = 960;  ///< pixels (PNG) or points (SVG)
  int height = 600;
};

/**
 * Draws `plot` to `path`, PNG or SVG by its extension: the margin (N) as a
 * line with the zero line, the infeasible intervals shaded red and
 * labelled, and beneath it one bar per leg where its foot is down.
 * @throws std::invalid_argument for another extension, sizes that differ,
 * times that do not increase, or a file that cannot be written.
 */
void DrawMarginPlot(const MarginPlot& plot, const std::string& path);

}  // namespace actpoly
