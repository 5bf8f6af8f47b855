#pragma once

// Whether two exact routes found the same facets.

#include <gtest/gtest.h>

#include <unordered_map>
#include <vector>

#include "minkowski/facet_enumeration.h"

namespace actpoly::internal::minkowski {

/** a and b are the same facets: as many, each of a's exact faces one of
 * b's, with a normal equal to 1e-12. */
inline void ExpectSameFacets(const std::vector<EnumeratedFacet>& a, const std::vector<EnumeratedFacet>& b) {
  ASSERT_EQ(a.size(), b.size());
  std::unordered_map<FaceKey, Vec6, FaceKeyHash> normals;
  for (const EnumeratedFacet& f : b) normals.emplace(f.face, f.normal);
  for (const EnumeratedFacet& f : a) {
    const auto it = normals.find(f.face);
    ASSERT_NE(it, normals.end());
    EXPECT_LT((it->second - f.normal).norm(), 1e-12);
  }
}

}  // namespace actpoly::internal::minkowski
