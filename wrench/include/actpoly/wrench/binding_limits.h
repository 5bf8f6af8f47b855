#pragma once

// Which contact limits bind on a facet of the FWP.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "actpoly/wrench/required_wrench.h"
#include "actpoly/wrench/stance.h"

namespace actpoly {

/** What limits a contact at a wrench: the rows of its force set that are
 * tight, by kind. */
struct BindingLimits {
  std::string contact;
  int torque_limits = 0;    ///< tight actuation (joint-torque) rows
  int friction_faces = 0;   ///< tight friction-cone rows (faces and normal-force bounds)
};

/**
 * The contact limits that bind on facet `row` of the FWP of `stance`: for
 * each contact, the face of F_i maximising G_iᵀa (a the facet's normal),
 * and which of F_i's actuation and friction rows hold with equality on it.
 */
std::vector<BindingLimits> BindingLimitsOnFacet(const Stance& stance, const Eigen::Ref<const Wrench>& a);

}  // namespace actpoly
