#pragma once

#include <vector>

#include "actpoly/wrench/internal/minkowski_sum.h"
#include "actpoly/wrench/stance.h"

namespace actpoly::internal {

/** The summands G_i Q_i of a stance's wrench polytope: Q_i the contacts'
 * actuation polytopes P_i (the AWP) or force sets F_i (the FWP), which must
 * be bounded and known. */
std::vector<Summand> StanceSummands(const Stance& stance, Conversion ContactSets::*set);

}  // namespace actpoly::internal
