#include "minkowski/hash_table.h"

#include <gtest/gtest.h>

#include "minkowski/face_key.h"

namespace actpoly::internal::minkowski {
namespace {

TEST(HashTableTest, InternTableNumbersKeysInTheOrderFirstInserted) {
  InternTable<Mask, MaskHash> table;
  EXPECT_EQ(table.Insert(0b101), (std::pair<int, bool>{0, true}));
  EXPECT_EQ(table.Insert(0b11), (std::pair<int, bool>{1, true}));
  EXPECT_EQ(table.Insert(0b101), (std::pair<int, bool>{0, false}));
  EXPECT_EQ(table.Find(0b11), 1);
  EXPECT_EQ(table.Find(0b111), -1);
  // Past the first growth (64 slots, at most half full).
  for (Mask m = 100; m < 300; ++m) table.Insert(m);
  EXPECT_EQ(table.size(), 202);
  EXPECT_EQ(table.key(2), Mask{100});
  EXPECT_EQ(table.Find(299), 201);
  table.Clear();
  EXPECT_EQ(table.size(), 0);
  EXPECT_EQ(table.Find(0b101), -1);
  EXPECT_EQ(table.Insert(0b11), (std::pair<int, bool>{0, true}));
}

TEST(HashTableTest, HashSlotsVisitOnlyTheEntriesOfOneHash) {
  HashSlots slots;
  // Hashes sharing their top bits land in the same run of slots.
  slots.Put(0x1000, 7);
  slots.Put(0x1001, 8);
  slots.Put(0x1000, 9);
  std::vector<int> visited;
  slots.Probe(0x1000, [&](int id) {
    visited.push_back(id);
    return false;
  });
  EXPECT_EQ(visited, (std::vector<int>{7, 9}));
  visited.clear();
  slots.Probe(0x1000, [&](int id) {
    visited.push_back(id);
    return true;  // stop at the first
  });
  EXPECT_EQ(visited, (std::vector<int>{7}));
  slots.Clear();
  slots.Probe(0x1000, [&](int) { return ADD_FAILURE() << "cleared", true; });
}

TEST(HashTableTest, FaceKeysOfEqualMasksAreEqualAndHashAlike) {
  FaceKey a, b;
  a.masks[0] = b.masks[0] = 0b110;
  a.masks[3] = b.masks[3] = 0b1;
  EXPECT_TRUE(a == b);
  EXPECT_EQ(FaceKeyHash{}(a), FaceKeyHash{}(b));
  b.masks[3] = 0b10;
  EXPECT_FALSE(a == b);
  // The hash of a key with one mask changed, from its sum (as the walk
  // forms ridge keys).
  EXPECT_EQ(FaceKeyHash::Sum(b), FaceKeyHash::Sum(a) + (Mask{0b10} - Mask{0b1}) * FaceKeyHash::kOdd[3]);
}

}  // namespace
}  // namespace actpoly::internal::minkowski
