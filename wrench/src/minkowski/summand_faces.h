#pragma once

// The summands of a walk: each one's points in the walk's coordinates, its
// facets and edge graph, and the faces the walk has met (SummandFaces), and
// what the walk asks of all of them at once (SummandSet).

#include <Eigen/Core>
#include <array>
#include <deque>
#include <vector>

#include "actpoly/geometry/internal/span_counter.h"
#include "face_key.h"
#include "hash_table.h"

namespace actpoly::internal::minkowski {

/** What is known about a face of one summand: its vertex set, dimension,
 * points whose differences span it (span[0] and span[1..dim]), and its
 * facets (found when first asked for). */
struct SummandFace {
  Mask mask = 0;
  int dim = 0;
  std::array<int, 4> span{};
  bool facets_known = false;
  std::vector<Mask> facets;
};

/**
 * One summand of a walk, in the walk's k coordinates (zero-padded to 6):
 * its points, its incidence tolerance (relative to its extent), its facets
 * as vertex sets, its edge graph, the faces met so far (numbered, in a
 * deque so that a face's address stays valid as faces are added), and each
 * point's number in the top walk. Keeps its memory from walk to walk.
 */
class SummandFaces {
 public:
  /** Takes the summand's points (k × n, the walk's coordinates: the walk
   * centres them),
   * its facets and its points' numbers in the top walk (null: 0 … n − 1);
   * forgets the faces of the last walk. */
  template <typename Coordinates>
  void Reset(const Coordinates& coordinates, const std::vector<Mask>& facets, int dimension,
             const std::vector<int>* global) {
    points_.setZero(6, coordinates.cols());
    points_.topRows(dimension) = coordinates;
    Prepare(facets, dimension, global);
  }

  const Points6& points() const { return points_; }
  int num_points() const { return static_cast<int>(points_.cols()); }
  double tol() const { return tol_; }
  /** Point j's number in the top walk. */
  const std::vector<int>& global() const { return global_; }
  const std::vector<Mask>& facets() const { return facets_; }

  /** The face with vertex set m (made when first met). */
  SummandFace& Face(Mask m) {
    const int id = face_ids_.Find(m);
    return id >= 0 ? faces_[id] : NewFace(m);
  }

  /** The facets of `face` (one of this summand's): its intersections with
   * the summand's facets that have one dimension less. */
  const std::vector<Mask>& FaceFacets(SummandFace& face);

  /** The face maximising u, and the maximum. */
  Mask Support(const Vec6& u, double* value) const;

  /** The smallest face containing the vertices m: the intersection of the
   * facets that contain them. */
  Mask Closure(Mask m) const;

  /** The vertices off S joined to a vertex of S by an edge. */
  Mask Neighbours(Mask S) const {
    Mask candidates = 0;
    for (Mask m = S; m; m &= m - 1) candidates |= adjacent_[std::countr_zero(m)];
    return candidates & ~S;
  }

  /** Spanning direction t (1 ≤ t ≤ face.dim) of one of this summand's faces. */
  Vec6 Direction(const SummandFace& face, int t) const {
    return points_.col(face.span[t]) - points_.col(face.span[0]);
  }

  /** The largest distance of a point from the centroid. */
  double Extent() const { return points_.colwise().norm().maxCoeff(); }

 private:
  void Prepare(const std::vector<Mask>& facets, int dimension, const std::vector<int>* global);
  /** Kept out of line: Face is called by the ten thousand, and finds the
   * face almost always. */
  [[gnu::noinline]] SummandFace& NewFace(Mask m);

  Points6 points_;
  double tol_ = 0.0;
  int dimension_ = 0;
  std::vector<Mask> facets_;
  std::vector<Mask> adjacent_;  // adjacent_[v]: v's neighbours in the edge graph
  InternTable<Mask, MaskHash> face_ids_;
  std::deque<SummandFace> faces_;
  std::vector<int> global_;
};

/** Each summand's face of one face of the sum. */
using SummandFacePointers = std::array<SummandFace*, kMaxSummands>;

/** The summands of one walk, and what the walk asks of all of them. */
class SummandSet {
 public:
  /** count summands (their memory kept from the last walk). */
  void Resize(int count) {
    if (static_cast<int>(summands_.size()) < count) summands_.resize(count);
    count_ = count;
  }
  int size() const { return count_; }
  SummandFaces& operator[](int i) { return summands_[i]; }
  const SummandFaces& operator[](int i) const { return summands_[i]; }

  /** Each summand's face of S. */
  SummandFacePointers Faces(const FaceKey& S) {
    SummandFacePointers faces{};
    for (int i = 0; i < count_; ++i) faces[i] = &summands_[i].Face(S.masks[i]);
    return faces;
  }

  /** The face maximising u, and the maximum (the sum of the summands'). */
  FaceKey Support(const Vec6& u, double* value = nullptr) const;

  /** Adds the directions spanning face S to `span`. */
  void AddDirections(const FaceKey& S, SpanCounter& span);

  /** The spanning directions of the faces, summand by summand, and `extra`
   * columns more for the caller. */
  Columns6 Directions(const SummandFacePointers& faces, int extra = 0) const;

  /** Σ dim S_i. */
  int FaceDimensionSum(const FaceKey& S) {
    int dims = 0;
    for (int i = 0; i < count_; ++i) dims += summands_[i].Face(S.masks[i]).dim;
    return dims;
  }

  /** A face in the top walk's vertex numbers, and back. */
  FaceKey ToGlobal(const FaceKey& S) const;
  FaceKey ToLocal(const FaceKey& global) const;

  /** Every sum of one vertex of each S_i. */
  std::vector<VertexKey> MemberKeys(const FaceKey& S) const;

  /** Σ of the summands' extents. */
  double Extent() const;

 private:
  std::vector<SummandFaces> summands_;
  int count_ = 0;
};

}  // namespace actpoly::internal::minkowski
