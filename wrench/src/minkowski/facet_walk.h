#pragma once

// The facet-to-facet walk behind StructuredMinkowskiSum and
// StructuredPlaneSection (internal/minkowski_sum.h): its tables, the
// workspace that keeps them from sum to sum, and the FacetWalk class.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "face_key.h"
#include "hash_table.h"
#include "ridge_enumerator.h"
#include "ridge_table.h"
#include "summand_faces.h"

namespace actpoly::internal::minkowski {

/** A summand of a walk: its points (columns, in the walk's ambient space)
 * and its facets as sets of those points. */
struct PointSummand {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, kMaxSummandVertices> points;
  std::vector<Mask> facets;
};

/** What one walk collects and computes with: its facets (face, normal,
 * support value), their ridges (RidgeTable), each facet's summand faces, a
 * degenerate facet's ridges (degenerate_ridges[degenerate_of[f]], −1 for a
 * product facet), the summands, and scratch (a facet's ridges, a
 * sub-walk's summands). Everything keeps its memory from walk to walk. */
struct WalkTables {
  WalkTables() : ridges(facets) {}
  WalkTables(const WalkTables&) = delete;
  WalkTables& operator=(const WalkTables&) = delete;

  /** Forgets the last walk's facets and ridges (memory kept). */
  void Clear();

  InternTable<FaceKey, FaceKeyHash> facets;
  std::vector<Vec6> normals;
  std::vector<double> values;
  RidgeTable ridges;
  std::vector<SummandFacePointers> facet_faces;
  std::vector<int> degenerate_of;
  std::vector<std::vector<Ridge>> degenerate_ridges;
  int degenerate_count = 0;  // the lists in use, from the front
  SummandSet summands;
  RidgeEnumerator enumerator;
  std::vector<Ridge> scratch_ridges;
  std::vector<PointSummand> sub_summands;
  std::vector<std::vector<int>> sub_members, sub_global;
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

/**
 * The facet-to-facet walk over Σ_i Q_i, the Q_i given by their points in an
 * ambient Rᵈ (d ≤ 6). Works in the k-dimensional linear hull of the sum's
 * directions. Each facet found puts its ridges into the ridge table with
 * itself on one side; a ridge lies on exactly two facets, so the walk
 * crosses only the ridges whose other side is still unknown (one rotation
 * per ridge). A facet whose summand faces are not independent (degenerate)
 * gets its ridges by enumeration (RidgeEnumerator), and its vertices from a
 * walk over those faces, one dimension down.
 */
class FacetWalk {
 public:
  /** A facet of a face, as its face key in the top walk's vertex numbers and
   * its outward normal within the face in the top walk's ambient
   * coordinates: both intrinsic to the face, whichever walk meets it. */
  struct KnownRidge {
    FaceKey face;
    Vec6 normal;
  };
  /** Facets of faces already walked: a face shared by several facets is
   * walked once. */
  using FaceMemo = std::unordered_map<FaceKey, std::vector<KnownRidge>, FaceKeyHash>;

  /** `global` numbers each summand's points as the top walk does, and
   * `to_top` maps the summands' ambient coordinates to the top walk's (null
   * and empty: this is the top walk). */
  FacetWalk(WalkWorkspace& workspace, const std::vector<PointSummand>& summands,
            std::shared_ptr<FaceMemo> memo = nullptr, const std::vector<std::vector<int>>* global = nullptr,
            const Basis6& to_top = {}, int depth = 0);

  int dimension() const { return dimension_; }
  int num_facets() const { return tables_.facets.size(); }
  const std::string& message() const { return message_; }
  /** The linear hull's basis (d × k), its complement (d × (d − k)) and the
   * offset: the sum lies in offset + span(basis). */
  const Basis6& basis() const { return basis_; }
  const Basis6& complement() const { return complement_; }
  const Point6& offset() const { return offset_; }
  /** Facet f: its face, unit normal (in the walk's coordinates and in the
   * ambient space) and support value (relative to the offset). */
  const FaceKey& face(int f) const { return tables_.facets.key(f); }
  const Vec6& normal(int f) const { return tables_.normals[f]; }
  Point6 AmbientNormal(int f) const { return basis_ * tables_.normals[f].head(dimension_); }
  double value(int f) const { return tables_.values[f]; }
  const SummandSet& summands() const { return summands_; }

  /** Finds every facet; false (with message()) on a numerical failure. */
  bool Walk();

  /** The facet that a direction u leads to (LiftToFacet, then its support
   * face), or −1 (with message()). */
  int FacetAt(Vec6 u);

  /** What the crossings from facet f share: its summand faces, from
   * Ridges. */
  struct FacetFrame {
    explicit FacetFrame(int facet) : f(facet) {}
    int f;
    SummandFacePointers faces{};
  };

  /** The ridges of facet frame.f (only those whose other side is not found
   * yet, when `open_only`); a product facet's without their normals unless
   * `with_normals`. */
  bool Ridges(FacetFrame& frame, std::vector<Ridge>& ridges, bool with_normals, bool open_only = false);

  /** Crosses a ridge of frame.f: the facet on its other side (new or known),
   * or −1 (with message()). Without rotating (and without the ridge's
   * normal) when the ridge table has it; else by rotating about the ridge,
   * whose tight candidates usually give the facet's face; else the support
   * query at the rotated normal decides. */
  int Cross(FacetFrame& frame, Ridge& ridge) {
    const int g = tables_.ridges.Other(ridge, frame.f);
    return g >= 0 ? g : CrossByRotation(frame, ridge);
  }

  /** The value h of a ridge's normal r on the ridge: r·x ≤ h on its facet. */
  double RidgeValue(const Ridge& ridge) const {
    double h = 0.0;
    for (int i = 0; i < summands_.size(); ++i) {
      h += ridge.normal.dot(summands_[i].points().col(std::countr_zero(ridge.face.masks[i])));
    }
    return h;
  }

  /** The vertices (as keys) on facet f: every member sum when the summand
   * faces are independent (the facet is a product), else the vertices of
   * the walk over those faces. */
  bool FacetVertexKeys(int f, std::vector<VertexKey>& keys);

  /** Every vertex of the sum, as keys. */
  bool AllVertexKeys(std::vector<VertexKey>& keys);

 private:
  bool Fail(const std::string& why) {
    message_ = why;
    return false;
  }

  Vec6 StartDirection() const;

  /** Cross, always by rotation. */
  int CrossByRotation(FacetFrame& frame, Ridge& ridge);

  /** Records facet f and g as the two sides of the ridge a rotation crossed
   * from f to g: g's own ridges usually include it already, but a ridge of
   * g numbered differently (rounding at a degenerate facet) must not be
   * crossed again. */
  void AttachBoth(const Ridge& ridge, int f, int g) {
    tables_.ridges.Attach(ridge.face, ridge.sum, f);
    tables_.ridges.Attach(ridge.face, ridge.sum, g);
  }

  /** Calls visit(R, FaceKeyHash::Sum(R), i) for each ridge R of product
   * facet S (summand faces `faces`): its facets replace one S_i by a facet
   * of S_i, as its directions are independent. */
  template <typename Visit>
  void ForEachProductRidge(const FaceKey& S, const SummandFacePointers& faces, const Visit& visit) {
    const std::uint64_t sum = FaceKeyHash::Sum(S);
    for (int i = 0; i < summands_.size(); ++i) {
      if (faces[i]->dim == 0) continue;
      for (Mask T : summands_[i].FaceFacets(*faces[i])) {
        FaceKey R = S;
        R.masks[i] = T;
        visit(R, sum + (T - S.masks[i]) * FaceKeyHash::kOdd[i], i);
      }
    }
  }

  /** Makes a pending ridge normal of product facet frame.f (a frame Ridges
   * has seen). The ridge replaces summand i's face S_i by its facet T; its
   * outward normal r is the part of d = w_out − w_T (w_out a point of S_i
   * off T, w_T one of T) orthogonal to the ridge's directions (T's and the
   * other summands' faces') and to the facet's normal, negated. */
  bool RidgeNormal(FacetFrame& frame, Ridge& ridge);

  /** The orthonormal basis (padded to 6 rows) of the span of face S's
   * directions. */
  Basis6 FaceBasis(const FaceKey& S);

  /** The faces S_i of a face as the summands of a walk in the coordinates
   * of the orthonormal columns B, which span their directions. To
   * tables_.sub_summands, with tables_.sub_members[i] listing the points
   * kept. */
  void FaceSummands(const FaceKey& S, const Basis6& B);

  /** The walk over face S's summand faces in the coordinates B, sharing the
   * memo; its summands' members are in tables_.sub_members. */
  FacetWalk SubWalk(const FaceKey& S, const Basis6& B);

  /** Ridges of a degenerate facet (RidgeEnumerator), remembered for the
   * translates of its face. */
  bool DegenerateRidges(const FaceKey& S, const Vec6& u, std::vector<Ridge>& ridges);

  /** Snaps u to the facet of its support face S — the part of u orthogonal
   * to S's directions, normalised — and returns that facet's number (new or
   * known), keyed by the support face of the snapped normal; −1 when S or
   * that face does not span a hyperplane. */
  int AddFacet(Vec6 u, const FaceKey& S);

  /** Facet `face` (unit normal u, support value `value`): its number, new
   * or known; −1 (with message()) when a new degenerate facet's ridges
   * cannot be found. A new facet's ridges go into the ridge table with it
   * on one side; a degenerate facet's are enumerated now (DegenerateRidges),
   * and kept for their normals. */
  int Record(const FaceKey& face, const Vec6& u, double value, const SummandFacePointers* known_faces = nullptr);

  WalkWorkspace& workspace_;
  WalkTables& tables_;
  SummandSet& summands_ = tables_.summands;
  int depth_;
  int dimension_ = 0;
  Basis6 basis_, complement_;
  Basis6 to_top_;  // this walk's coordinates to the top walk's ambient ones
  Point6 offset_;
  std::string message_;
  bool broken_ = false;  // Record failed: the tables are incomplete
  std::shared_ptr<FaceMemo> memo_;
};

}  // namespace actpoly::internal::minkowski
