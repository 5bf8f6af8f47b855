#pragma once

// The ridges of a degenerate facet (one whose summand faces are not
// independent), enumerated from the faces of its summand faces.

#include <array>
#include <string>
#include <vector>

#include "actpoly/geometry/internal/span_counter.h"
#include "actpoly/geometry/tolerances.h"
#include "face_key.h"
#include "hash_table.h"
#include "ridge_table.h"
#include "summand_faces.h"

namespace actpoly::internal::minkowski {

/**
 * The ridges of facet S (normal u) of a sum whose summand faces S_i are
 * not independent, from the faces of the S_i. A ridge is a sum of faces
 * R_i ⊆ S_i, and some faces G_i ⊆ R_i of the S_i have independent
 * directions that span the ridge's (the cells of the mixed subdivision of
 * the ridge that generic linear liftings of its summands induce are such
 * sums). So each choice of faces G_i whose directions are independent and,
 * with u, span k − 1 dimensions leaves a normal ±r; it is a ridge's when
 * every G_i lies on the face of S_i that r maximises, and the ridge is the
 * sum of those faces. A ridge found from several choices is kept once;
 * when no choice was its own faces (a ridge whose faces are not
 * independent), its normal is snapped to them, as a facet's normal is
 * snapped to its faces.
 *
 * Its scratch (the faces to choose from, the ridges found, their normals
 * by hash) keeps its memory from facet to facet.
 */
class RidgeEnumerator {
 public:
  /** Appends the ridges of S to `ridges`; false (with *why) when a ridge
   * found does not have one dimension less than the facet. */
  bool Enumerate(SummandSet& summands, int dimension, const FaceKey& S, const Vec6& u, std::vector<Ridge>& ridges,
                 std::string* why);

 private:
  /** Each summand's faces of dimension ≥ 1 of S_i (a point adds no
   * direction), and room[i]: how many directions summands i… can add. */
  void Choices(SummandSet& summands, const FaceKey& S);
  /** Chooses faces of summands i… (the span so far in span_). */
  void Choose(int i);
  /** At k − 1 dimensions spanned by the choice: its normal ±r, and the
   * ridge it picks when every chosen face lies on the face r picks. */
  void Leaf(int used);
  bool Known(const Vec6& r) const;

  // The call's arguments, for Choose and Leaf.
  SummandSet* summands_ = nullptr;
  const FaceKey* facet_ = nullptr;
  int dimension_ = 0;

  std::array<std::vector<SummandFace*>, kMaxSummands> choices_;  // deque elements: they stay put
  std::array<int, kMaxSummands + 1> room_{};
  std::array<const SummandFace*, kMaxSummands> chosen_{};
  // In all 6 coordinates (zero from k on), so that the leaf's loops have a
  // fixed length.
  SpanCounter span_{6, kRelativeRankTolerance};
  // The ridges found, numbered by face (the first choice's normal, or an
  // exact one's), with whether that choice was exactly the ridge's faces
  // (else its normal is snapped to them), and their normals by a hash of
  // their truncation to multiples of 2⁻³⁰: a ridge whose faces are not
  // independent is found again from every basis among its faces, and a
  // choice that gives its normal again (to 10⁻¹²) stops there.
  InternTable<FaceKey, FaceKeyHash> seen_;
  std::vector<Ridge> found_;
  std::vector<bool> exact_;
  HashSlots by_normal_;
};

}  // namespace actpoly::internal::minkowski
