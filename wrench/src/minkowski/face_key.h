#pragma once

// The keys of the structured sum's walk: a face of the sum as one vertex set
// per summand, a vertex of the sum as one vertex per summand, their hashes,
// and the fixed-size vectors the walk computes in.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

#include "actpoly/wrench/internal/minkowski_sum.h"

namespace actpoly::internal::minkowski {

using Mask = std::uint64_t;
/** A vector of a walk's linear hull (k ≤ 6), zero-padded to 6 entries so
 * that every product is fixed-size. */
using Vec6 = Eigen::Matrix<double, 6, 1>;
/** Summand points in those coordinates, one column each, stored inline. */
using Points6 = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxSummandVertices>;
/** A walk's bases and points, at most 6 × 6 and stored inline: the walk and
 * its sub-walks make products of them by the hundred thousand. */
using Basis6 = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using Point6 = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

/** A face of the sum: one vertex set per summand. */
struct FaceKey {
  std::array<Mask, kMaxSummands> masks{};
  // Without a branch per mask: compared keys are mostly equal (a hash
  // match), and an early exit is then mispredicted.
  bool operator==(const FaceKey& other) const {
    Mask difference = 0;
    for (int i = 0; i < kMaxSummands; ++i) difference |= masks[i] ^ other.masks[i];
    return difference == 0;
  }
};

/** A face key's hash: a sum of the masks times odd constants (independent
 * products, not a chain of dependent ones), then mixed, so that the top bits
 * (which pick a slot) depend on every mask bit. A sum, so a key's hash
 * without one summand's mask costs one product more. */
struct FaceKeyHash {
  static constexpr std::array<std::uint64_t, kMaxSummands> kOdd = {
      0x9e3779b97f4a7c15ULL, 0xbf58476d1ce4e5b9ULL, 0x94d049bb133111ebULL, 0xd6e8feb86659fd93ULL,
      0xa0761d6478bd642fULL, 0xe7037ed1a0b428dbULL, 0x8ebc6af09c88c6e3ULL, 0x589965cc75374cc3ULL};
  static std::uint64_t Sum(const FaceKey& key) {
    std::uint64_t sum = 0;
    for (int i = 0; i < kMaxSummands; ++i) sum += key.masks[i] * kOdd[i];
    return sum;
  }
  static std::uint64_t Mix(std::uint64_t h) {
    h ^= h >> 31;
    h *= 0xbf58476d1ce4e5b9ULL;
    return h ^ (h >> 29);
  }
  std::uint64_t operator()(const FaceKey& key) const { return Mix(Sum(key)); }
};

struct MaskHash {
  std::uint64_t operator()(Mask m) const { return (m ^ (m >> 29)) * 0x9e3779b97f4a7c15ULL; }
};

/** One vertex of the sum: a vertex index per summand. */
using VertexKey = std::array<std::uint8_t, kMaxSummands>;

struct VertexKeyHash {
  size_t operator()(const VertexKey& key) const {
    std::uint64_t h = 0;
    for (std::uint8_t v : key) h = h * 131 + v;
    return static_cast<size_t>(h);
  }
};

/** At most six vectors of R⁶, one per column. */
using Columns6 = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;

}  // namespace actpoly::internal::minkowski
