#pragma once

#include <cstdint>
#include <memory>

#include "actpoly/backends/backend.h"
#include "actpoly/geometry/tolerances.h"

/** @file
 * The constructors behind the registry (MakeBackend). Users call MakeBackend;
 * tests reach the options here.
 */

namespace actpoly::internal {

/** DdOptions::work_budget's default (word operations), and how many
 * floating-point operations one exact one is worth (GMP rationals against
 * doubles). */
inline constexpr std::uint64_t kDefaultDdWorkBudget = 5'000'000'000ULL;
inline constexpr std::uint64_t kExactOperationCost = 50;

/** Options of our double-description backend. */
struct DdOptions {
  /** Skip the floating-point run and compute in GMP rationals ("dd_exact"). */
  bool exact_only = false;
  /** |row · ray| below this counts as zero in the floating-point run (rows
   * unit, rays max-normalised). Tests raise it to force the exact fallback. */
  double zero_tolerance = kRelativeIncidenceTolerance;
  /** The most work (word operations: dot products and adjacency tests) a
   * floating-point run does before it stops with kNumericalFailure ("over
   * the work budget"); the exact run may do kExactOperationCost times less, as
   * each of its operations costs that much more. A count, so that the
   * outcome does not depend on the machine; the default bounds one
   * conversion to seconds. */
  std::uint64_t work_budget = kDefaultDdWorkBudget;
};

std::unique_ptr<ConversionBackend> MakeDdBackend(const DdOptions& options);

/** cddlib 0.94 (Debian): floating point ("cdd") or GMP rational ("cdd_exact"). */
std::unique_ptr<ConversionBackend> MakeCddBackend(bool exact);

/** qhull (Debian libqhull-r): facets with qhull's default merging; H→V by
 * polarity about an interior point. Bounded sets only. */
std::unique_ptr<ConversionBackend> MakeQhullBackend();

/** CGAL 5.5 (Debian libcgal-dev): convex_hull_3 / halfspace_intersection_3 in
 * R³, the dD Triangulation elsewhere; exact predicates ("cgal") or exact
 * constructions too ("cgal_exact"). Bounded sets only. */
std::unique_ptr<ConversionBackend> MakeCgalBackend();
std::unique_ptr<ConversionBackend> MakeCgalExactBackend();

}  // namespace actpoly::internal
