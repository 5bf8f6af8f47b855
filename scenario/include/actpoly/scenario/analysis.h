#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "actpoly/scenario/scenario.h"
#include "actpoly/wrench/feasible_region.h"
#include "actpoly/wrench/stance_optimiser.h"

namespace actpoly {

/** A wrench query's answer: from the FWP's H-rep, and contact forces that
 * realise it from the lifted LP (an independent route; both are reported). */
struct WrenchQueryResult {
  Wrench wrench;
  /** w ∈ FWP by the H-rep; none when the FWP could not be computed (its
   * status says why) or w lies within the H-rep's accuracy of its boundary
   * (kRelativeVerificationTolerance of its scale): the LP still answers. */
  std::optional<bool> feasible;
  bool lp_feasible = false;  ///< by the lifted LP
  /** Scaled distance to the FWP boundary (N): −∞ for an empty FWP, NaN when
   * the FWP could not be computed. */
  double margin = 0.0;
  std::vector<Eigen::Vector3d> contact_forces;  ///< when lp_feasible
};

/** A static CoM query: the required wrench and its answer. */
struct ComQueryResult {
  Eigen::Vector3d com;
  WrenchQueryResult answer;
};

/** Everything `actpoly analyze` computes for a scenario. */
struct Analysis {
  std::vector<ResolvedContact> contacts;
  Stance stance;
  Conversion awp{}, fwp{}, cwc{};
  std::vector<WrenchQueryResult> wrench_queries{};
  std::vector<ComQueryResult> com_queries{};
  std::optional<Region> feasible_region{}, support_region{}, actuation_region{};
  std::optional<StanceOptimum> stance_optimum{};  ///< when queries.optimise_stance
  double characteristic_length = kDefaultCharacteristicLength;
  std::string backend{};
  std::map<std::string, double> timings_us{};  ///< per stage
};

/** Progress of a long batch of queries: done of total. */
using Progress = std::function<void(std::size_t done, std::size_t total)>;

/**
 * The scenario's contacts, polytopes (AWP by the zonotope formula when every
 * leg's polytope is a parallelepiped, else by the structured sum; FWP by the
 * structured sum; CWC), queries, regions and, when asked, the stance
 * optimiser (OptimiseStance from the scenario's CoM, feet and reference
 * point, with the default options and the analysis' characteristic length).
 * @throws std::invalid_argument for what ResolveContacts rejects.
 */
Analysis Analyze(const Scenario& scenario, const Progress& progress = nullptr);

/** The RESULT.json document of docs/scenario.md. */
std::string AnalysisJson(const Analysis& analysis);

}  // namespace actpoly
