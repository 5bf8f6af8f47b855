#pragma once

// The ridges of a walk's facets: each ridge with the facets on its two
// sides, and each facet's ridges in order.

#include <array>
#include <cstdint>
#include <vector>

#include "face_key.h"
#include "hash_table.h"

namespace actpoly::internal::minkowski {

/** A facet of a facet, with its outward normal r inside the facet. A ridge
 * of a product facet gets r only when a crossing needs it: until then
 * `pending` is the summand whose face the ridge replaces by a facet of it. */
struct Ridge {
  FaceKey face;
  Vec6 normal;
  int pending = -1;
  std::uint64_t sum = 0;  // FaceKeyHash::Sum(face)
};

/**
 * Every ridge of the facets a walk has found, numbered, with the facets on
 * its two sides (−1 while one is not found), and each facet's list of its
 * ridges' numbers. The table keeps hashes, not faces: a ridge is the one
 * hashed alike whose first facet's face contains it, as a ridge lies on two
 * facets only — so the table reads the facets' faces from `facets`.
 */
class RidgeTable {
 public:
  explicit RidgeTable(const InternTable<FaceKey, FaceKeyHash>& facets) : facets_(facets) {}

  /** Forgets every ridge and keeps the memory. */
  void Clear() {
    slots_.Clear();
    sides_.clear();
    first_.clear();
    numbers_.clear();
  }

  /** The number of ridge R (FaceKeyHash::Sum `sum`), or −1. */
  int Number(const FaceKey& R, std::uint64_t sum) const;

  /** Records facet f on ridge R: on its first side when R is new, else on
   * its second unless f is on it already. Returns the ridge's number. */
  int Attach(const FaceKey& R, std::uint64_t sum, int f);

  /** The facet other than f known on the ridge's other side, or −1. */
  int Other(const Ridge& ridge, int f) const {
    const int id = Number(ridge.face, ridge.sum);
    if (id < 0) return -1;
    const std::array<int, 2>& on = sides_[id];
    return on[0] == f ? on[1] : on[0];
  }

  /** Whether ridge `number` still lacks its second facet. */
  bool IsOpen(int number) const { return sides_[number][1] < 0; }

  /** Starts the list of the next facet's ridges (facets are listed in the
   * order they are numbered), and adds ridge `number` to it. */
  void BeginFacet() { first_.push_back(static_cast<int>(numbers_.size())); }
  void List(int number) { numbers_.push_back(number); }

  /** Facet f's ridges' numbers, in the order they were listed. */
  const int* Listed(int f) const { return numbers_.data() + first_[f]; }

  int size() const { return static_cast<int>(sides_.size()); }

 private:
  const InternTable<FaceKey, FaceKeyHash>& facets_;
  HashSlots slots_;  // ridge numbers by their face's hash
  std::vector<std::array<int, 2>> sides_;
  std::vector<int> first_, numbers_;
};

}  // namespace actpoly::internal::minkowski
