#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "actpoly/backends/backend.h"

/** Random inputs and helpers shared by the backends' property tests. */
namespace actpoly::testing {

/** dd must always succeed. Another backend may report a numerical failure
 * (qhull's topology errors on near-degenerate 6-D duals, say), which is
 * honest and tagged in the statistics, but whatever it returns as a success
 * must be right. */
inline bool MaySkip(const std::string& name, const Conversion& result) {
  if (result.status != ConversionStatus::kNumericalFailure || name == "dd") return false;
  RC_TAG(name + " reported a numerical failure");
  return true;
}

/** Whether this build has the backend (ACTPOLY_WITH_*). */
inline bool Registered(const std::string& name) {
  const std::vector<std::string> known = KnownBackends();
  return std::find(known.begin(), known.end(), name) != known.end();
}

/** n Gaussian points in Rᵈ, from a seed the property draws (so that a
 * failure shrinks on d, n and the seed). */
inline Eigen::MatrixXd GaussianPoints(int d, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd V(d, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < d; ++i) V(i, j) = normal(rng);
  }
  return V;
}

/** Few points in high dimension keep the facet counts (and the LP-based
 * support checks) modest in 6 and 7 dimensions. */
inline int MaxPoints(int d) { return d <= 4 ? 24 : (d == 5 ? 14 : 11); }

}  // namespace actpoly::testing
