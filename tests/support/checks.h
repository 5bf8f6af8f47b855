#pragma once

#include <gtest/gtest.h>

#include "actpoly/backends/conversion.h"

/** @file
 * The three correctness checks of DESIGN.md §5 applied to one conversion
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

}  // namespace actpoly::testing
