// The ridges of a facet whose faces' dimensions add up to more than five,
// by the enumeration's decisions one dimension down: the choices of four
// rows inside its faces, its normal a fixed fifth row.

#include "facet_enumeration.h"

namespace actpoly::internal::minkowski {

bool FacetEnumeration::Ridges(int f, std::vector<EnumeratedFacet>& ridges) {
  const EnumeratedFacet& facet = facets_[f];
  // The normal's largest entry (at least 1/√6, far beyond its error) is
  // not zero.
  facet.normal.cwiseAbs().maxCoeff(&axis_);
  for (Eigen::Index k = 0; k < 6; ++k) axis_row_[k] = k == axis_ ? 1 : 0;
  axis_approx_ = ToDoubleDouble(axis_row_);
  ridges.clear();
  ridge_index_.Clear();
  ridges_ = &ridges;
  fixed_ = 1;
  for (size_t i = 0; i < parts_.size(); ++i) within_[i] = facet.face.masks[i];
  Q_.col(0) = facet.normal;
  R_.col(0) = Vec6::Unit(0);
  const bool done = Descend(0, 1);
  for (size_t i = 0; i < parts_.size(); ++i) within_[i] = parts_[i].faces.all;
  fixed_ = 0;
  ridges_ = nullptr;
  return done;
}

bool FacetEnumeration::InKnownRidge() const {
  for (const EnumeratedFacet& ridge : *ridges_) {
    bool inside = true, partial = false;
    for (size_t i = 0; i < parts_.size() && inside; ++i) {
      const Option& option = parts_[i].options[chosen_[i]];
      if (option.dim == 0) continue;
      inside = (option.points & ~ridge.face.masks[i]) == 0;
      partial |= ridge.face.masks[i] != within_[i];
    }
    if (inside && partial) return true;
  }
  return false;
}

}  // namespace actpoly::internal::minkowski
