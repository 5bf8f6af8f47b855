#pragma once

#include <gmpxx.h>

#include <vector>

namespace actpoly::internal {

/**
 * The rational that a double most plausibly stands for: the first continued-
 * fraction convergent p/q (q ≤ 10⁷) within 4 ulp of x, else x exactly.
 * Exact inputs (small integers and ratios) survive the unit normalisation of
 * H-rep rows this way; anything else is kept bit for bit.
 */
mpq_class Rationalise(double x);

/** Each row of the m × D row-major matrix M divided by its largest |entry|
 * (a positive scaling, harmless for a cone) and rationalised entrywise. */
std::vector<mpq_class> RationaliseRows(const std::vector<double>& M, int m, int D);

}  // namespace actpoly::internal
