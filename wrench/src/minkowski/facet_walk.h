#pragma once

// The facet-to-facet walk behind StructuredMinkowskiSum and
// StructuredPlaneSection (internal/minkowski_sum.h): the walk's keys and
// tables, and the FacetWalk class, whose members are defined in
// facet_walk.cc (the walk), section_walk.cc (a plane's section) and
// ridge_enumeration.cc (a degenerate facet's ridges).

#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "actpoly/geometry/internal/span_counter.h"
#include "actpoly/geometry/demand.h"
#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/internal/minkowski_sum.h"
#include "walk_tables.h"

namespace actpoly::internal::minkowski {

/**
 * The facet-to-facet walk over Σ_i Q_i, the Q_i given by their points in an
 * ambient Rᵈ (d ≤ 6). Works in the k-dimensional linear hull of the sum's
 * directions. Each facet found puts its ridges into a ridge table with
 * itself on one side; a ridge lies on exactly two facets, so the walk
 * rotates only about the ridges whose other side is still unknown (one
 * rotation per facet found). A facet whose summand faces are not
 * independent gets its ridges by enumeration (EnumeratedRidges), and its
 * vertices from a walk over those faces, one dimension down.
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

  int dimension() const { return k_; }
  int num_facets() const { return static_cast<int>(tables_.faces.size()); }
  const std::string& message() const { return message_; }
  /** The linear hull's basis (d × k), its complement (d × (d − k)) and the
   * offset: the sum lies in offset + span(basis). */
  const Basis6& basis() const { return basis_; }
  const Basis6& complement() const { return complement_; }
  const Point6& offset() const { return offset_; }
  /** Facet f: its face, unit normal in the ambient space and support value
   * (relative to the offset). */
  const FaceKey& face(int f) const { return tables_.faces.key(f); }
  Point6 AmbientNormal(int f) const { return basis_ * tables_.normals[f].head(k_); }
  double value(int f) const { return tables_.values[f]; }

  /** Finds every facet; false (with message()) on a numerical failure. */
  bool Walk();

  /** The plane of a section, z(c) = p0 + D c in this walk's coordinates,
   * with the tolerances of its walk: `tol` for incidence, `corner_tol` for
   * corners computed from different facets (rounding apart, far inside the
   * verification tolerance). */
  struct SectionPlane {
    Vec6 p0;
    Eigen::Matrix<double, 6, 2> D;
    double tol, corner_tol;
    bool Same(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const { return (D * (a - b)).norm() <= corner_tol; }
  };

  /** Where facet f meets the plane: the points c = base + τ t, τ ∈ [lo, hi],
   * t the counter-clockwise direction about the section; the facet's ridges
   * bound τ, and `exits` are those at hi (within tolerance). */
  struct SectionEdge {
    Eigen::Vector2d base, t;
    double lo = 0.0, hi = 0.0;
    std::vector<Ridge> exits;
    Eigen::Vector2d Point(double tau) const { return base + tau * t; }
  };

  enum class Meets { kEdge, kPoint, kNot };

  /**
   * The polygon in which the plane z(c) = p0 + D c (c ∈ R², this walk's
   * coordinates) cuts the sum, by walking only the facets it crosses: from
   * the facet reached from u (an outward normal of the sum at a point of the
   * section), along each facet's edge of the section (Section) to the ridge
   * where it ends, and across that ridge, counter-clockwise until the walk
   * is back. Where an edge ends on several ridges at once (the plane passes
   * through a face of codimension three or more), the next edge is found
   * among the facets around that corner (NextAtCorner). To `facets` and
   * `corners` (corner e ends edge e). Checked on the way: each edge begins
   * where the last one ended and turns left, the turns add up to one
   * winding, no facet is met twice, and every corner is on the inner side of
   * every facet walked. For a sum of full dimension (k = 6). False (with
   * message()) when a check fails or the section is not a polygon (it
   * touches the sum in a segment or a point): the caller then cuts the
   * whole H-rep.
   */
  bool WalkSection(const Vec6& p0, const Eigen::Matrix<double, 6, 2>& D, Vec6 u, std::vector<int>& facets,
                   std::vector<Eigen::Vector2d>& corners);

  /** The facet whose edge of the section begins at `corner`, to `next`: a
   * breadth-first search from facet f over the facets through the corner's
   * point, crossing their ridges through it. −1 (with message()) when none
   * is found among the first few hundred. */
  int NextAtCorner(int f, const Eigen::Vector2d& corner, const SectionPlane& plane, SectionEdge& next);

  /** The value h of a ridge's normal r on the ridge: r·x ≤ h on its facet. */
  double RidgeValue(const Ridge& ridge) const {
    double h = 0.0;
    for (int i = 0; i < L_; ++i) h += ridge.normal.dot(W_[i].col(std::countr_zero(ridge.face.masks[i])));
    return h;
  }

  /** What the crossings from facet f share: its summand faces, from
   * Ridges. */
  struct FacetFrame {
    explicit FacetFrame(int facet) : f(facet) {}
    int f;
    std::array<LegFace*, kMaxSummands> faces{};
  };

  /** The facet on the other side of a ridge of frame.f (new or known), or −1
   * (with message()). Found without rotating (and without the ridge's
   * normal) when the ridge table has it; else the rotation's tight
   * candidates usually give its face; else the support query decides. */
  int Neighbour(FacetFrame& frame, Ridge& ridge) {
    const int g = Across(ridge, frame.f);
    return g >= 0 ? g : Cross(frame, ridge);
  }

  /** The facet across a ridge of frame.f by rotating about it: Neighbour
   * without the ridge table. */
  int Cross(FacetFrame& frame, Ridge& ridge);

  /** The number of ridge R (FaceKeyHash::Sum `sum`) in the ridge table, or
   * −1. The table keeps hashes, not faces: a ridge is the one hashed alike
   * whose first facet's face contains R's, as a ridge lies on two facets
   * only. */
  int RidgeNumber(const FaceKey& R, std::uint64_t sum) const;

  /** The facet other than f known on ridge `ridge`'s other side, or −1. */
  int Across(const Ridge& ridge, int f) const {
    const int id = RidgeNumber(ridge.face, ridge.sum);
    if (id < 0) return -1;
    const std::array<int, 2>& on = tables_.sides[id];
    return on[0] == f ? on[1] : on[0];
  }

  /** Records facet f on ridge R (FaceKeyHash::Sum `sum`): on its first side
   * when R is new, else on its second unless f is on it already. Returns
   * the ridge's number. */
  int Side(const FaceKey& R, std::uint64_t sum, int f);

  /** Makes facets f and g the two sides of the ridge a rotation crossed
   * from f to g: g's own ridges usually include it already, but a ridge of
   * g numbered differently (rounding at a degenerate facet) must not be
   * crossed again. */
  void Join(const Ridge& ridge, int f, int g) {
    Side(ridge.face, ridge.sum, f);
    Side(ridge.face, ridge.sum, g);
  }

  /** The vertices (as keys) on facet f: every member sum when the summand
   * faces are independent (the facet is a product), else the vertices of
   * the walk over those faces. */
  bool FacetVertexKeys(int f, std::vector<VertexKey>& keys);

  /** Every vertex of the sum, as keys. */
  bool AllVertexKeys(std::vector<VertexKey>& keys);

 private:
  /** adjacent[v] = vertex v's neighbours in the summand's edge graph: w is
   * one iff the facets containing both meet in exactly {v, w}. */
  static void Adjacency(const std::vector<Mask>& facets, int n, std::vector<Mask>& adjacent);

  bool Fail(const std::string& why) {
    message_ = why;
    return false;
  }

  Vec6 StartDirection() const {
    // Fixed and irrational-looking, so that it is generic for real inputs.
    static const double kStart[6] = {0.8173, -0.3109, 0.5407, 0.2213, -0.6871, 0.1597};
    Vec6 u = Vec6::Zero();
    u.head(k_) = Eigen::Map<const Eigen::VectorXd>(kStart, k_).normalized();
    return u;
  }

  /** Summand i's face with vertex set m (made when first met). */
  LegFace& Face(int i, Mask m) {
    const int id = leg_face_ids_[i].Find(m);
    return id >= 0 ? leg_faces_[i][id] : NewFace(i, m);
  }

  /** Kept out of line: Face is called by the ten thousand, and finds the
   * face almost always. */
  [[gnu::noinline]] LegFace& NewFace(int i, Mask m);

  /** The facets of summand i's face `face`: its intersections with the
   * summand's facets that have one dimension less. */
  const std::vector<Mask>& FaceFacets(int i, LegFace& face);

  int FaceDimensionSum(const FaceKey& S) {
    int dims = 0;
    for (int i = 0; i < L_; ++i) dims += Face(i, S.masks[i]).dim;
    return dims;
  }

  /** The face of summand i maximising u, with the maximum. */
  Mask LegSupport(int i, const Vec6& u, double* value) const;

  FaceKey Support(const Vec6& u, double* value = nullptr) const;

  /** Adds the directions spanning face S (with summand skip_leg's face
   * replaced by `replacement`) to `span`. */
  void AddDirections(const FaceKey& S, SpanCounter& span, int skip_leg = -1, Mask replacement = 0);

  static Vec6 Vector(const SpanCounter& span, int q, int k) {
    Vec6 v = Vec6::Zero();
    v.head(k) = Eigen::Map<const Eigen::VectorXd>(span.basis_vector(q), k);
    return v;
  }

  /** The smallest face of summand i containing the vertices m: the
   * intersection of the summand's facets that contain them. */
  Mask Closure(int i, Mask m) const;

  /** Rotates u towards r (r ⊥ u, r ⊥ face S of u) until a new vertex of some
   * summand becomes tight; zero if none does (every vertex is on S). The
   * tie of vertex j is at angle θ with cos θ a + sin θ b = 0, a = u·(w_j − x)
   * < 0 and b = r·(w_j − x); θ ∈ (0, π) falls as b/(−a) grows, so the first
   * tie maximises b/(−a), and then u' ∝ b u − a r. Only the neighbours of
   * S_i in the edge graph can tie first: the face they join S_i in is
   * connected. With `reached`, also the face S plus the candidates tight at
   * the new direction, each summand's grown vertex set closed to the
   * smallest face containing it (Closure): the neighbour's face, unless a
   * summand's face there is larger still. */
  Vec6 Rotate(const Vec6& u, const Vec6& r, const FaceKey& S, FaceKey* reached = nullptr) const;

  /** Rotates a generic direction about its support face until that face
   * spans a hyperplane. */
  bool LiftToFacet(Vec6& u);

  /** Facet f's part of the section (SectionEdge): an edge, one point, or
   * nothing (also when the plane is parallel to the facet or runs along one
   * of its ridges, which a section through facets and ridges never does). */
  Meets Section(int f, const SectionPlane& plane, SectionEdge& edge);

  /** The ridges of facet frame.f (only those whose other side is not found
   * yet, when `open_only`); a product facet's without their normals unless
   * `with_normals`. */
  bool Ridges(FacetFrame& frame, std::vector<Ridge>& ridges, bool with_normals, bool open_only = false);

  /** Calls visit(R, FaceKeyHash::Sum(R), i) for each ridge R of product
   * facet S (summand faces `faces`): its facets replace one S_i by a facet
   * of S_i, as its directions are independent. */
  template <typename Visit>
  void ForEachProductRidge(const FaceKey& S, const std::array<LegFace*, kMaxSummands>& faces, const Visit& visit) {
    const std::uint64_t sum = FaceKeyHash::Sum(S);
    for (int i = 0; i < L_; ++i) {
      if (faces[i]->dim == 0) continue;
      for (Mask T : FaceFacets(i, *faces[i])) {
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

  /** The spanning directions of faces S_i (one per summand), summand by
   * summand, and `extra` columns more for the caller. */
  Columns6 Directions(const std::array<LegFace*, kMaxSummands>& faces, int extra = 0) const;

  /** The orthonormal basis (padded to 6 rows) of the span of face S's
   * directions. */
  Basis6 FaceBasis(const FaceKey& S);

  /** The faces S_i of a face as the summands of a walk in the coordinates
   * of the orthonormal columns B, which span the directions of the faces of
   * the summands in `legs` (a set of summand numbers); every other summand
   * is one point of its face. To tables_.sub_summands, with
   * tables_.sub_members[i] listing the points kept. */
  void FaceSummands(const FaceKey& S, unsigned legs, const Basis6& B);

  /** The walk over face S's summand faces (those of `legs`, the others as
   * points) in the coordinates B, sharing the memo; its summands' members
   * are in tables_.sub_members. */
  FacetWalk SubWalk(const FaceKey& S, unsigned legs, const Basis6& B);

  /** Ridges of a facet whose summand faces are not independent
   * (EnumeratedRidges), remembered for the translates of its face. */
  bool DegenerateRidges(const FaceKey& S, const Vec6& u, std::vector<Ridge>& ridges);

  /** The ridges of facet S (normal u) whose summand faces S_i are not
   * independent, from the faces of the S_i. A ridge is a sum of faces
   * R_i ⊆ S_i, and some faces G_i ⊆ R_i of the S_i have independent
   * directions that span the ridge's (the cells of the mixed subdivision of
   * the ridge that generic linear liftings of its summands induce are such
   * sums). So each choice of faces G_i whose directions are independent
   * and, with u, span k − 1 dimensions leaves a normal ±r; it is a ridge's
   * when every G_i lies on the face of S_i that r maximises, and the ridge
   * is the sum of those faces. A ridge found from several choices is kept
   * once; when no choice was its own faces (a ridge whose faces are not
   * independent), its normal is snapped to them, as AddFacet snaps a
   * facet's. */
  bool EnumeratedRidges(const FaceKey& S, const Vec6& u, std::vector<Ridge>& ridges);
  FaceKey ToGlobal(const FaceKey& S) const;

  FaceKey ToLocal(const FaceKey& global) const;

  /** Every sum of one member of each S_i. */
  std::vector<VertexKey> MemberKeys(const FaceKey& S) const;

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
  int Record(const FaceKey& face, const Vec6& u, double value,
             const std::array<LegFace*, kMaxSummands>* known_faces = nullptr);

  WalkWorkspace& workspace_;
  WalkTables& tables_;
  int depth_;
  int L_ = 0, k_ = 0;
  // The summands' state, in the tables of this depth (see WalkTables).
  std::vector<Points6>& W_ = tables_.W;
  std::vector<double>& tol_ = tables_.tol;
  std::vector<std::vector<Mask>>& leg_facets_ = tables_.leg_facets;
  std::vector<std::vector<Mask>>& adjacent_ = tables_.adjacent;
  /** Each summand's faces met so far, numbered. */
  std::vector<InternTable<Mask, MaskHash>>& leg_face_ids_ = tables_.leg_face_ids;
  std::vector<std::deque<LegFace>>& leg_faces_ = tables_.leg_faces;
  std::vector<std::vector<int>>& global_ = tables_.global;
  Basis6 basis_, complement_, facet_basis_;
  Basis6 to_top_;  // this walk's coordinates to the top walk's ambient ones
  Point6 offset_;
  std::string message_;
  bool broken_ = false;  // Record failed: the tables are incomplete
  std::shared_ptr<FaceMemo> memo_;
};

}  // namespace actpoly::internal::minkowski
