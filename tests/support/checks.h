#pragma once

#include <gtest/gtest.h>

#include "actpoly/backends/conversion.h"

/** @file
 * The three correctness checks of docs/design.md §5 applied to one conversion
 * result, against its input: validity, tightness, support-function
 * completeness, plus the consistency of the reported incidence.
 */

namespace actpoly::testing {

/** Checks a V→H result against its input P. */
::testing::AssertionResult IsCorrectHRepresentation(const VPolytope& P, const Conversion& result, unsigned seed,
                                                    int directions = 100);

/** Checks an H→V result against its input P. */
::testing::AssertionResult IsCorrectVRepresentation(const HPolytope& P, const Conversion& result, unsigned seed,
                                                    int directions = 100);

/**
 * Validity and completeness of an H-rep H of conv(points), without an LP
 * over H's rows: every point satisfies every row (to 1e-9 of the points'
 * scale), and in each of `directions` random directions u the point that
 * maximises u is optimal on H too — u lies in the cone of the rows tight
 * there (a small feasibility LP) — so that H's support function equals the
 * points' there. For sums whose H-reps have thousands of near-degenerate
 * rows, on which the support LP itself is slow.
 */
::testing::AssertionResult IsValidAndSupported(const HPolytope& H, const VPolytope& points, unsigned seed,
                                               int directions = 3);

}  // namespace actpoly::testing
