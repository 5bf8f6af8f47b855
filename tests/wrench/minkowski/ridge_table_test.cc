#include "minkowski/ridge_table.h"

#include <gtest/gtest.h>

namespace actpoly::internal::minkowski {
namespace {

FaceKey Key(Mask a, Mask b) {
  FaceKey key;
  key.masks[0] = a;
  key.masks[1] = b;
  return key;
}

// A ridge attached from two facets: the table finds it by its key (within
// its first facet's face) and gives each side the other.
TEST(RidgeTableTest, ARidgeKnowsTheFacetsOnItsTwoSides) {
  InternTable<FaceKey, FaceKeyHash> facets;
  RidgeTable ridges(facets);
  const FaceKey f0 = Key(0b0011, 0b01), f1 = Key(0b0011, 0b10), ridge = Key(0b0011, 0);
  const FaceKey shared = Key(0b0001, 0b01);  // within f0's face
  facets.Insert(f0);
  facets.Insert(f1);
  ridges.BeginFacet();
  const int r = ridges.Attach(shared, FaceKeyHash::Sum(shared), 0);
  ridges.List(r);
  EXPECT_EQ(ridges.Number(shared, FaceKeyHash::Sum(shared)), r);
  EXPECT_TRUE(ridges.IsOpen(r));
  EXPECT_EQ(ridges.Other(Ridge{shared, Vec6::Zero(), -1, FaceKeyHash::Sum(shared)}, 0), -1);
  // The same ridge attached from facet 1: then closed, and each side sees the other.
  EXPECT_EQ(ridges.Attach(shared, FaceKeyHash::Sum(shared), 1), r);
  EXPECT_FALSE(ridges.IsOpen(r));
  const Ridge known{shared, Vec6::Zero(), -1, FaceKeyHash::Sum(shared)};
  EXPECT_EQ(ridges.Other(known, 0), 1);
  EXPECT_EQ(ridges.Other(known, 1), 0);
  // Attaching a facet again changes nothing.
  EXPECT_EQ(ridges.Attach(shared, FaceKeyHash::Sum(shared), 0), r);
  EXPECT_EQ(ridges.Other(known, 0), 1);
  // A ridge never attached is not found.
  EXPECT_EQ(ridges.Number(ridge, FaceKeyHash::Sum(ridge)), -1);
  EXPECT_EQ(*ridges.Listed(0), r);
  EXPECT_EQ(ridges.size(), 1);
  ridges.Clear();
  EXPECT_EQ(ridges.Number(shared, FaceKeyHash::Sum(shared)), -1);
}

}  // namespace
}  // namespace actpoly::internal::minkowski
