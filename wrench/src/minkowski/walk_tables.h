#pragma once

// The facet walk's keys (a face of a sum as one vertex set per summand),
// hash tables, per-depth tables and workspace, and the fixed-size
// Gram–Schmidt its snaps use.

#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "actpoly/geometry/tolerances.h"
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

/**
 * Numbered entries by hash, in open addressing: linear probing from the
 * hash's top bits, at most half full, so that adding an entry allocates only
 * when the table grows. The storage of InternTable and of the walk's ridge
 * table.
 */
class HashSlots {
 public:
  void Put(std::uint64_t h, int id) {
    entries_.push_back({h, id});
    if (2 * entries_.size() > slots_.size()) {
      Grow();
    } else {
      Place(entries_.back());
    }
  }

  /** Calls visit(id) for each entry hashed h (and only those), from h's home
   * slot to the first free one, until visit returns true. */
  template <typename Visit>
  void Probe(std::uint64_t h, const Visit& visit) const {
    if (slots_.empty()) return;
    for (size_t s = static_cast<size_t>(h >> shift_); slots_[s].id >= 0; s = (s + 1) & (slots_.size() - 1)) {
      if (slots_[s].hash == h && visit(slots_[s].id)) return;
    }
  }

  /** Forgets every entry and keeps the memory, in time proportional to the
   * number of entries: each entry's slot is found from its home slot (slots
   * freed before it may lie on the way). */
  void Clear() {
    const size_t mask = slots_.size() - 1;
    for (const Slot& entry : entries_) {
      size_t s = static_cast<size_t>(entry.hash >> shift_);
      while (slots_[s].hash != entry.hash || slots_[s].id != entry.id) s = (s + 1) & mask;
      slots_[s].id = -1;
    }
    entries_.clear();
  }

 private:
  struct Slot {
    std::uint64_t hash = 0;
    int id = -1;
  };

  void Place(const Slot& entry) {
    size_t s = static_cast<size_t>(entry.hash >> shift_);
    while (slots_[s].id >= 0) s = (s + 1) & (slots_.size() - 1);
    slots_[s] = entry;
  }

  void Grow() {
    const size_t size = std::max<size_t>(64, 2 * slots_.size());
    shift_ = 64 - std::countr_zero(size);
    slots_.assign(size, Slot{});
    for (const Slot& entry : entries_) Place(entry);
  }

  std::vector<Slot> slots_, entries_;
  int shift_ = 64;
};

/** Numbers distinct keys 0, 1, 2, … in the order they are first inserted. */
template <typename Key, typename Hash>
class InternTable {
 public:
  /** The key's number, and whether it is new. */
  std::pair<int, bool> Insert(const Key& key) {
    const std::uint64_t h = Hash{}(key);
    if (const int id = Find(key, h); id >= 0) return {id, false};
    slots_.Put(h, static_cast<int>(keys_.size()));
    keys_.push_back(key);
    return {static_cast<int>(keys_.size()) - 1, true};
  }

  /** The key's number, or −1. */
  int Find(const Key& key) const { return Find(key, Hash{}(key)); }

  const Key& key(int id) const { return keys_[id]; }
  int size() const { return static_cast<int>(keys_.size()); }

  /** Forgets every key and keeps the memory. */
  void Clear() {
    slots_.Clear();
    keys_.clear();
  }

 private:
  int Find(const Key& key, std::uint64_t h) const {
    int found = -1;
    slots_.Probe(h, [&](int id) {
      if (!(keys_[id] == key)) return false;
      found = id;
      return true;
    });
    return found;
  }

  std::vector<Key> keys_;
  HashSlots slots_;
};

/** A summand of a walk: its points (columns, in the walk's ambient space)
 * and its facets as sets of those points. */
struct PointSummand {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMaxSummandVertices> points;
  std::vector<Mask> facets;
};

/** What is known about a face of one summand: its vertex set, dimension,
 * points whose differences span it (span[0] and span[1..dim]), and its
 * facets. */
struct LegFace {
  Mask mask = 0;
  int dim = 0;
  std::array<int, 4> span{};
  bool facets_known = false;
  std::vector<Mask> facets;
};

/** A facet of a facet, with its outward normal r inside the facet. A ridge
 * of a product facet gets r only when a crossing needs it: until then
 * `pending` is the summand whose face the ridge replaces by a facet of it. */
struct Ridge {
  FaceKey face;
  Vec6 normal;
  int pending = -1;
  std::uint64_t sum = 0;  // FaceKeyHash::Sum(face)
};

/** What a walk collects: its facets (face, normal, support value); every
 * ridge of the facets found so far, with the facets on its two sides (−1
 * while one is not found); a degenerate facet's ridges (with their normals:
 * degenerate_ridges[degenerate_of[f]], −1 for a product facet); and its
 * summands' state and its scratch, which keep their memory from walk to
 * walk. */
struct WalkTables {
  InternTable<FaceKey, FaceKeyHash> faces;
  std::vector<Vec6> normals;
  std::vector<double> values;
  HashSlots ridge_slots;  // ridge numbers by their face's hash
  std::vector<std::array<int, 2>> sides;
  // Facet f's ridges' numbers from ridge_of[first_ridge[f]] on, in the
  // order FacetWalk::Ridges lists them.
  std::vector<int> first_ridge, ridge_of;
  std::vector<int> degenerate_of;
  std::vector<std::array<LegFace*, kMaxSummands>> facet_faces;  // each facet's summand faces
  std::vector<std::vector<Ridge>> degenerate_ridges;
  int degenerate_count = 0;  // the lists in use, from the front
  // Per summand (every walk has the top walk's number of summands).
  std::vector<Points6> W;
  std::vector<double> tol;
  std::vector<std::vector<Mask>> leg_facets, adjacent;
  std::vector<InternTable<Mask, MaskHash>> leg_face_ids;
  std::vector<std::deque<LegFace>> leg_faces;  // a deque: references stay valid as faces are added
  std::vector<std::vector<int>> global;
  // Scratch: the ridges of a facet, and a sub-walk's summands, their
  // members and their global numbers.
  std::vector<Ridge> ridges;
  std::vector<PointSummand> sub_summands;
  std::vector<std::vector<int>> sub_members, sub_global;
  // Scratch of a section edge (its ridges' crossing parameters) and of a
  // degenerate facet's ridge enumeration (each summand's faces to choose
  // from, the ridges found by face, whether each was found from its own
  // faces, and their normals by hash).
  std::vector<double> section_taus;
  std::array<std::vector<LegFace*>, kMaxSummands> ridge_choices;
  InternTable<FaceKey, FaceKeyHash> ridge_seen;
  std::vector<Ridge> ridge_found;
  std::vector<bool> ridge_exact;
  HashSlots ridge_normals;
};

/** The tables of a sum's walks, one per nesting depth (a walk's sub-walks
 * are one deeper). A caller computing sum after sum may keep one and pass
 * it to each, so that a sum's thousands of facets and tens of thousands of
 * ridges reuse the last one's memory; one thread uses it at a time. */
class WalkWorkspace {
 public:
  /** Depth `depth`'s tables, emptied (their memory kept). */
  WalkTables& At(int depth);

 private:
  std::array<WalkTables, 8> depths_;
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

/** Removes from u its part in the span of M's columns, which must be
 * independent: false when a column adds less than kRelativeRankTolerance of
 * its length to the span of those before it. Gram–Schmidt as in
 * SpanCounter (a column much cancelled goes through twice), in fixed-size
 * vectors that stay in registers: SpanCounter's general loops cost twice as
 * much, and every product facet of a walk is snapped here. */
inline bool OrthogonaliseAgainst(const Columns6& M, Vec6& u) {
  const int n = static_cast<int>(M.cols());
  Eigen::Matrix<double, 6, 6> Q;
  for (int q = 0; q < n; ++q) {
    Vec6 w = M.col(q);
    const double length = w.norm();
    for (int p = 0; p < q; ++p) w -= Q.col(p).dot(w) * Q.col(p);
    double residual = w.norm();
    if (!(residual > kRelativeRankTolerance * length)) return false;
    if (residual < 0.5 * length) {
      // Much of the column was cancelled: once more, as SpanCounter does.
      for (int p = 0; p < q; ++p) w -= Q.col(p).dot(w) * Q.col(p);
      residual = w.norm();
    }
    Q.col(q) = w / residual;
  }
  for (int q = 0; q < n; ++q) u -= Q.col(q).dot(u) * Q.col(q);
  return true;
}

/** An orthogonal Q whose first `rank` columns span the columns of D. */
struct SpanBasis {
  int rank = 0;
  Eigen::MatrixXd Q;
};

inline SpanBasis Span(const Eigen::MatrixXd& D, int ambient) {
  if (D.cols() == 0) return {0, Eigen::MatrixXd::Identity(ambient, ambient)};
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(D);
  qr.setThreshold(kRelativeRankTolerance);
  return {static_cast<int>(qr.rank()), qr.householderQ()};
}

}  // namespace actpoly::internal::minkowski
