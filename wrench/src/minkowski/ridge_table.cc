#include "ridge_table.h"

namespace actpoly::internal::minkowski {

int RidgeTable::Number(const FaceKey& R, std::uint64_t sum) const {
  int found = -1;
  slots_.Probe(FaceKeyHash::Mix(sum), [&](int id) {
    const FaceKey& K = facets_.key(sides_[id][0]);
    Mask outside = 0;  // over every mask, unused ones zero: no branch
    for (int i = 0; i < kMaxSummands; ++i) outside |= R.masks[i] & ~K.masks[i];
    if (outside != 0) return false;
    found = id;
    return true;
  });
  return found;
}

int RidgeTable::Attach(const FaceKey& R, std::uint64_t sum, int f) {
  const int id = Number(R, sum);
  if (id < 0) {
    slots_.Put(FaceKeyHash::Mix(sum), static_cast<int>(sides_.size()));
    sides_.push_back({f, -1});
    return static_cast<int>(sides_.size()) - 1;
  }
  if (std::array<int, 2>& on = sides_[id]; on[0] != f && on[1] < 0) on[1] = f;
  return id;
}

}  // namespace actpoly::internal::minkowski
