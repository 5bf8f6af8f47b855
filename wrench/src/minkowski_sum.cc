#include "actpoly/wrench/internal/minkowski_sum.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <numbers>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "actpoly/backends/internal/canonical_form.h"
#include "actpoly/geometry/demand.h"
#include "actpoly/geometry/internal/select.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly::internal {
namespace {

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
};

/** The tables of this thread's walks, one per nesting depth (a walk's
 * sub-walks are one deeper), cleared and reused from sum to sum: a sum has
 * thousands of facets and tens of thousands of ridges, and fresh memory for
 * them each time costs more than the walk (page faults). */
WalkTables& TablesAt(int depth) {
  ACTPOLY_DEMAND(depth >= 0 && depth < 8);
  thread_local std::array<WalkTables, 8> pool;
  WalkTables& tables = pool[depth];
  tables.faces.Clear();
  tables.normals.clear();
  tables.values.clear();
  tables.ridge_slots.Clear();
  tables.sides.clear();
  tables.first_ridge.clear();
  tables.ridge_of.clear();
  tables.degenerate_of.clear();
  tables.facet_faces.clear();
  tables.degenerate_count = 0;
  return tables;
}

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
bool OrthogonaliseAgainst(const Columns6& M, Vec6& u) {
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

SpanBasis Span(const Eigen::MatrixXd& D, int ambient) {
  if (D.cols() == 0) return {0, Eigen::MatrixXd::Identity(ambient, ambient)};
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(D);
  qr.setThreshold(kRelativeRankTolerance);
  return {static_cast<int>(qr.rank()), qr.householderQ()};
}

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
  explicit FacetWalk(const std::vector<PointSummand>& summands, std::shared_ptr<FaceMemo> memo = nullptr,
                     const std::vector<std::vector<int>>* global = nullptr, const Basis6& to_top = {}, int depth = 0)
      : tables_(TablesAt(depth)), depth_(depth), memo_(memo ? std::move(memo) : std::make_shared<FaceMemo>()) {
    L_ = static_cast<int>(summands.size());
    for (auto* state : {&leg_facets_, &adjacent_}) state->resize(L_);
    W_.resize(L_);
    tol_.resize(L_);
    leg_face_ids_.resize(L_);
    leg_faces_.resize(L_);
    global_.resize(L_);
    const Eigen::Index d = summands.front().points.rows();
    offset_ = Point6::Zero(d);
    std::array<Point6, kMaxSummands> centroids;
    Eigen::Index columns = 0;
    for (int i = 0; i < L_; ++i) {
      const Eigen::Index n = summands[i].points.cols();
      if (global) {
        global_[i] = (*global)[i];
      } else {
        global_[i].resize(n);
        std::iota(global_[i].begin(), global_[i].end(), 0);
      }
      centroids[i] = summands[i].points.rowwise().mean();
      offset_ += centroids[i];
      columns += n;
      leg_facets_[i] = summands[i].facets;
    }
    if (to_top.size() == 0) {
      Eigen::MatrixXd directions(d, columns);
      for (int i = 0, first = 0; i < L_; first += static_cast<int>(summands[i].points.cols()), ++i) {
        directions.middleCols(first, summands[i].points.cols()) = summands[i].points.colwise() - centroids[i];
      }
      const SpanBasis hull = Span(directions, static_cast<int>(d));
      k_ = hull.rank;
      basis_ = hull.Q.leftCols(k_);
      complement_ = hull.Q.rightCols(d - k_);
      to_top_ = basis_;
    } else {
      // A sub-walk's summands are given in their facet's own coordinates,
      // which they span.
      k_ = static_cast<int>(d);
      basis_ = Basis6::Identity(d, d);
      complement_.resize(d, 0);
      to_top_ = to_top;
    }
    for (int i = 0; i < L_; ++i) {
      const int n = static_cast<int>(summands[i].points.cols());
      W_[i].setZero(6, n);
      W_[i].topRows(k_) = basis_.transpose() * (summands[i].points.colwise() - centroids[i]);
      const double extent = W_[i].colwise().norm().maxCoeff();
      tol_[i] = kRelativeIncidenceTolerance * std::max(extent, 1e-300);
      leg_face_ids_[i].Clear();
      Adjacency(leg_facets_[i], n, adjacent_[i]);
    }
  }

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
  bool Walk() {
    if (k_ == 0) return true;
    Vec6 u = StartDirection();
    if (k_ == 1) {
      AddFacet(u, Support(u));
      AddFacet(-u, Support(-u));
      return true;
    }
    if (!LiftToFacet(u)) return Fail("could not reach a first facet");
    if (AddFacet(u, Support(u)) < 0) return broken_ ? false : Fail("could not reach a first facet");
    // Facets are walked in the order they are found. A ridge is crossed
    // only while the facet on its other side is not found: a found facet's
    // ridges are in the ridge table from the moment it is found.
    std::vector<Ridge>& ridges = tables_.ridges;
    for (int f = 0; f < num_facets(); ++f) {
      FacetFrame frame(f);
      ridges.clear();
      if (!Ridges(frame, ridges, false, true)) return false;
      for (Ridge& ridge : ridges) {
        if (Cross(frame, ridge) < 0) return false;
      }
    }
    return true;
  }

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
                   std::vector<Eigen::Vector2d>& corners) {
    ACTPOLY_DEMAND(k_ == 6);
    if (!LiftToFacet(u)) return Fail("no facet at the section");
    int start = AddFacet(u, Support(u));
    if (start < 0) return broken_ ? false : Fail("no facet at the section");
    double extent = 0.0;
    for (int i = 0; i < L_; ++i) extent += W_[i].colwise().norm().maxCoeff();
    const SectionPlane plane{p0, D, kRelativeIncidenceTolerance * extent, kRelativeVerificationTolerance * extent};
    facets.clear();
    corners.clear();
    SectionEdge edge;
    const Meets meets = Section(start, plane, edge);
    if (meets == Meets::kNot) return Fail("the section misses the facet it starts from");
    if (meets == Meets::kPoint) {
      // The start touches the plane at a corner only: begin at a facet
      // around it whose edge begins there.
      start = NextAtCorner(start, edge.Point(edge.lo), plane, edge);
      if (start < 0) return false;
    }
    double turned = 0.0;
    for (int f = start; facets.empty() || f != start;) {
      if (std::find(facets.begin(), facets.end(), f) != facets.end()) {
        return Fail("the section walk meets a facet twice");
      }
      const Eigen::Vector2d corner = edge.Point(edge.hi);
      facets.push_back(f);
      corners.push_back(corner);
      SectionEdge next;
      int g = -1;
      if (edge.exits.size() == 1) {
        FacetFrame frame(f);
        g = Neighbour(frame, edge.exits.front());
        if (g < 0) return false;
        if (Section(g, plane, next) != Meets::kEdge || !plane.Same(next.Point(next.lo), corner)) g = -1;
      }
      if (g < 0) g = NextAtCorner(f, corner, plane, next);
      if (g < 0) return false;
      const double cross = edge.t.x() * next.t.y() - edge.t.y() * next.t.x();
      if (!(cross > 0.0)) return Fail("the section turns right at a corner");
      turned += std::atan2(cross, edge.t.dot(next.t));
      f = g;
      edge = std::move(next);
    }
    if (std::abs(turned - 2.0 * std::numbers::pi) > 1e-6) return Fail("the section winds more than once");
    for (const Eigen::Vector2d& corner : corners) {
      const Vec6 z = p0 + D * corner;
      for (const int f : facets) {
        if (tables_.normals[f].dot(z) > tables_.values[f] + plane.corner_tol) {
          return Fail("a corner of the section is outside a facet walked");
        }
      }
    }
    return true;
  }

  /** The facet whose edge of the section begins at `corner`, to `next`: a
   * breadth-first search from facet f over the facets through the corner's
   * point, crossing their ridges through it. −1 (with message()) when none
   * is found among the first few hundred. */
  int NextAtCorner(int f, const Eigen::Vector2d& corner, const SectionPlane& plane, SectionEdge& next) {
    constexpr size_t kMaxAround = 512;
    const Vec6 x = plane.p0 + plane.D * corner;
    std::vector<int> seen{f};
    std::vector<std::pair<int, Ridge>> todo;
    std::vector<Ridge> ridges;
    auto through = [&](int g) {
      ridges.clear();
      FacetFrame frame(g);
      if (!Ridges(frame, ridges, true)) return false;
      for (const Ridge& ridge : ridges) {
        if (RidgeValue(ridge) - ridge.normal.dot(x) <= plane.tol) todo.emplace_back(g, ridge);
      }
      return true;
    };
    if (!through(f)) return -1;
    for (size_t q = 0; q < todo.size() && seen.size() < kMaxAround; ++q) {
      FacetFrame frame(todo[q].first);
      const int g = Neighbour(frame, todo[q].second);
      if (g < 0) return -1;
      if (std::find(seen.begin(), seen.end(), g) != seen.end()) continue;
      seen.push_back(g);
      if (Section(g, plane, next) == Meets::kEdge && plane.Same(next.Point(next.lo), corner)) return g;
      if (!through(g)) return -1;
    }
    Fail("no edge of the section leaves a corner");
    return -1;
  }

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
  int Cross(FacetFrame& frame, Ridge& ridge) {
    const int f = frame.f;
    if (!RidgeNormal(frame, ridge)) return -1;
    FaceKey reached;
    const Vec6 next = Rotate(tables_.normals[f], ridge.normal, ridge.face, &reached);
    if (next.isZero()) {
      Fail("a ridge has no neighbouring facet");
      return -1;
    }
    int g = tables_.faces.Find(reached);
    // A new facet is usually the face reached; AddFacet keys it by its own
    // support query, so a wrong guess cannot make a wrong facet.
    if (g < 0) g = AddFacet(next, reached);
    if (!broken_ && (g < 0 || g == f)) {
      const FaceKey neighbour = Support(next);
      g = tables_.faces.Find(neighbour);
      if (g < 0) g = AddFacet(next, neighbour);
    }
    if (broken_) return -1;
    if (g < 0) {
      Fail("a rotation did not land on a facet");
      return -1;
    }
    Join(ridge, f, g);
    return g;
  }

  /** The number of ridge R (FaceKeyHash::Sum `sum`) in the ridge table, or
   * −1. The table keeps hashes, not faces: a ridge is the one hashed alike
   * whose first facet's face contains R's, as a ridge lies on two facets
   * only. */
  int RidgeNumber(const FaceKey& R, std::uint64_t sum) const {
    int found = -1;
    tables_.ridge_slots.Probe(FaceKeyHash::Mix(sum), [&](int id) {
      const FaceKey& K = tables_.faces.key(tables_.sides[id][0]);
      Mask outside = 0;  // over every mask, unused ones zero: no branch
      for (int i = 0; i < kMaxSummands; ++i) outside |= R.masks[i] & ~K.masks[i];
      if (outside != 0) return false;
      found = id;
      return true;
    });
    return found;
  }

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
  int Side(const FaceKey& R, std::uint64_t sum, int f) {
    const int id = RidgeNumber(R, sum);
    if (id < 0) {
      tables_.ridge_slots.Put(FaceKeyHash::Mix(sum), static_cast<int>(tables_.sides.size()));
      tables_.sides.push_back({f, -1});
      return static_cast<int>(tables_.sides.size()) - 1;
    }
    if (std::array<int, 2>& on = tables_.sides[id]; on[0] != f && on[1] < 0) on[1] = f;
    return id;
  }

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
  bool FacetVertexKeys(int f, std::vector<VertexKey>& keys) {
    const FaceKey& S = tables_.faces.key(f);
    if (FaceDimensionSum(S) == k_ - 1) {
      keys = MemberKeys(S);
      return true;
    }
    const std::vector<std::vector<int>>& members = tables_.sub_members;
    FacetWalk sub = SubWalk(S, (1u << L_) - 1, FaceBasis(S));
    if (!sub.Walk()) return Fail(sub.message());
    std::vector<VertexKey> sub_keys;
    if (!sub.AllVertexKeys(sub_keys)) return Fail(sub.message());
    keys.clear();
    for (const VertexKey& sub_key : sub_keys) {
      VertexKey key{};
      for (int i = 0; i < L_; ++i) key[i] = static_cast<std::uint8_t>(members[i][sub_key[i]]);
      keys.push_back(key);
    }
    return true;
  }

  /** Every vertex of the sum, as keys. */
  bool AllVertexKeys(std::vector<VertexKey>& keys) {
    keys.clear();
    if (k_ == 0) {
      keys.push_back(VertexKey{});
      return true;
    }
    std::unordered_set<VertexKey, VertexKeyHash> seen;
    std::vector<VertexKey> on_facet;
    for (int f = 0; f < num_facets(); ++f) {
      if (!FacetVertexKeys(f, on_facet)) return false;
      for (const VertexKey& key : on_facet) {
        if (seen.insert(key).second) keys.push_back(key);
      }
    }
    return true;
  }

 private:
  /** adjacent[v] = vertex v's neighbours in the summand's edge graph: w is
   * one iff the facets containing both meet in exactly {v, w}. */
  static void Adjacency(const std::vector<Mask>& facets, int n, std::vector<Mask>& adjacent) {
    const Mask all = n == 64 ? ~Mask{0} : (Mask{1} << n) - 1;
    adjacent.assign(n, 0);
    for (int v = 0; v < n; ++v) {
      for (int w = v + 1; w < n; ++w) {
        const Mask pair = (Mask{1} << v) | (Mask{1} << w);
        Mask common = all;
        for (Mask facet : facets) {
          if ((facet & pair) == pair) common &= facet;
        }
        if (common == pair) adjacent[v] |= Mask{1} << w, adjacent[w] |= Mask{1} << v;
      }
    }
  }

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
  [[gnu::noinline]] LegFace& NewFace(int i, Mask m) {
    const int id = leg_face_ids_[i].Insert(m).first;
    if (static_cast<size_t>(id) == leg_faces_[i].size()) leg_faces_[i].emplace_back();
    // In a slot an earlier walk may have used.
    LegFace& face = leg_faces_[i][id];
    face.mask = m;
    face.dim = 0;
    face.facets_known = false;
    face.facets.clear();
    face.span[0] = std::countr_zero(m);
    SpanCounter span(k_, kRelativeRankTolerance);
    for (Mask rest = m & (m - 1); rest && face.dim < 3; rest &= rest - 1) {
      const int j = std::countr_zero(rest);
      const Vec6 d = W_[i].col(j) - W_[i].col(face.span[0]);
      if (span.Add(d)) face.span[++face.dim] = j;
    }
    return face;
  }

  /** The facets of summand i's face `face`: its intersections with the
   * summand's facets that have one dimension less. */
  const std::vector<Mask>& FaceFacets(int i, LegFace& face) {
    // `face` is a deque element: it stays put as faces are added.
    const Mask m = face.mask;
    if (!face.facets_known) {
      for (Mask facet : leg_facets_[i]) {
        const Mask sub = m & facet;
        if (sub == m || sub == 0 || Face(i, sub).dim != face.dim - 1) continue;
        if (std::find(face.facets.begin(), face.facets.end(), sub) == face.facets.end()) face.facets.push_back(sub);
      }
      face.facets_known = true;
    }
    return face.facets;
  }

  int FaceDimensionSum(const FaceKey& S) {
    int dims = 0;
    for (int i = 0; i < L_; ++i) dims += Face(i, S.masks[i]).dim;
    return dims;
  }

  /** The face of summand i maximising u, with the maximum. */
  Mask LegSupport(int i, const Vec6& u, double* value) const {
    const Points6& W = W_[i];
    double h[kMaxSummandVertices];
    double best = -INFINITY;
    for (Eigen::Index j = 0; j < W.cols(); ++j) {
      h[j] = W.col(j).dot(u);
      best = std::max(best, h[j]);
    }
    Mask m = 0;
    const double floor = best - tol_[i];
    for (Eigen::Index j = 0; j < W.cols(); ++j) m |= static_cast<Mask>(h[j] >= floor) << j;
    *value = best;
    return m;
  }

  FaceKey Support(const Vec6& u, double* value = nullptr) const {
    FaceKey key;
    double total = 0.0;
    for (int i = 0; i < L_; ++i) {
      double best = 0.0;
      key.masks[i] = LegSupport(i, u, &best);
      total += best;
    }
    if (value) *value = total;
    return key;
  }

  /** Adds the directions spanning face S (with summand skip_leg's face
   * replaced by `replacement`) to `span`. */
  void AddDirections(const FaceKey& S, SpanCounter& span, int skip_leg = -1, Mask replacement = 0) {
    for (int i = 0; i < L_; ++i) {
      const LegFace& face = Face(i, i == skip_leg ? replacement : S.masks[i]);
      for (int t = 1; t <= face.dim; ++t) {
        const Vec6 d = W_[i].col(face.span[t]) - W_[i].col(face.span[0]);
        span.Add(d);
      }
    }
  }

  static Vec6 Vector(const SpanCounter& span, int q, int k) {
    Vec6 v = Vec6::Zero();
    v.head(k) = Eigen::Map<const Eigen::VectorXd>(span.basis_vector(q), k);
    return v;
  }

  /** The smallest face of summand i containing the vertices m: the
   * intersection of the summand's facets that contain them. */
  Mask Closure(int i, Mask m) const {
    const int n = static_cast<int>(W_[i].cols());
    Mask face = n == 64 ? ~Mask{0} : (Mask{1} << n) - 1;
    for (Mask facet : leg_facets_[i]) {
      const Mask skip = Mask{0} - static_cast<Mask>((facet & m) != m);  // all ones: the facet misses a vertex
      face &= facet | skip;
    }
    return face;
  }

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
  Vec6 Rotate(const Vec6& u, const Vec6& r, const FaceKey& S, FaceKey* reached = nullptr) const {
    struct Candidate {
      double a, b;
      int leg, vertex;
    };
    std::array<Candidate, kMaxSummands * kMaxSummandVertices> seen;
    int count = 0;
    double best_a = 0.0, best_b = 0.0;  // best_a = 0: no candidate yet
    for (int i = 0; i < L_; ++i) {
      const Points6& W = W_[i];
      const int on = std::countr_zero(S.masks[i]);
      const double top_u = W.col(on).dot(u), top_r = W.col(on).dot(r);
      Mask candidates = 0;
      for (Mask m = S.masks[i]; m; m &= m - 1) candidates |= adjacent_[i][std::countr_zero(m)];
      for (candidates &= ~S.masks[i]; candidates; candidates &= candidates - 1) {
        const int j = std::countr_zero(candidates);
        const double a = W.col(j).dot(u) - top_u, b = W.col(j).dot(r) - top_r;
        // A vertex with a ≥ 0 is on S within tolerance and cannot be the
        // first tie; else b/(−a) > best_b/(−best_a), without dividing (both
        // −a > 0). Selects, not branches: which vertex wins is unpredictable.
        const bool better = (a < 0.0) & ((best_a == 0.0) | (b * -best_a > best_b * -a));
        best_a = internal::Select(better, a, best_a);
        best_b = internal::Select(better, b, best_b);
        seen[count++] = {a, b, i, j};
      }
    }
    if (best_a == 0.0) return Vec6::Zero();
    const Vec6 next = best_b * u - best_a * r;
    const double length = next.norm();
    if (reached) {
      // Candidate j's value at the new direction, relative to S_i's, is
      // (best_b a − best_a b) / length; it is on the face within tolerance.
      *reached = S;
      for (int c = 0; c < count; ++c) {
        const Candidate& x = seen[c];
        const bool tight = best_b * x.a - best_a * x.b >= -tol_[x.leg] * length;
        reached->masks[x.leg] |= static_cast<Mask>(tight) << x.vertex;
      }
      for (int i = 0; i < L_; ++i) {
        if (reached->masks[i] != S.masks[i]) reached->masks[i] = Closure(i, reached->masks[i]);
      }
    }
    return next / length;
  }

  /** Rotates a generic direction about its support face until that face
   * spans a hyperplane. */
  bool LiftToFacet(Vec6& u) {
    for (int step = 0; step < k_; ++step) {
      const FaceKey S = Support(u);
      SpanCounter span(k_, kRelativeRankTolerance);
      span.Add(u);
      AddDirections(S, span);
      if (span.rank() == k_) break;
      const int free = span.rank();
      span.CompleteBasis();
      const Vec6 r = Vector(span, free, k_);
      Vec6 next = Rotate(u, r, S);
      if (next.isZero()) next = Rotate(u, -r, S);
      if (next.isZero()) return false;
      u = next;
    }
    return true;
  }

  /** Facet f's part of the section (SectionEdge): an edge, one point, or
   * nothing (also when the plane is parallel to the facet or runs along one
   * of its ridges, which a section through facets and ridges never does). */
  Meets Section(int f, const SectionPlane& plane, SectionEdge& edge) {
    const Vec6 u = tables_.normals[f];
    const Eigen::Vector2d a = plane.D.transpose() * u;  // the facet's row in c
    const double a_norm = a.norm();
    if (!(a_norm > kRelativeRankTolerance * plane.D.norm())) return Meets::kNot;
    edge.t = Eigen::Vector2d(-a.y(), a.x()) / a_norm;
    edge.base = a * ((tables_.values[f] - u.dot(plane.p0)) / (a_norm * a_norm));
    const Vec6 z = plane.p0 + plane.D * edge.base, dz = plane.D * edge.t;
    const double step = dz.norm();  // z moves by step per unit of τ
    std::vector<Ridge>& ridges = tables_.ridges;
    ridges.clear();
    FacetFrame frame(f);
    if (!Ridges(frame, ridges, true)) return Meets::kNot;
    thread_local std::vector<double> taus;
    taus.clear();
    edge.lo = -INFINITY;
    edge.hi = INFINITY;
    for (const Ridge& ridge : ridges) {
      const double s = ridge.normal.dot(dz), rhs = RidgeValue(ridge) - ridge.normal.dot(z);
      if (std::abs(s) <= kRelativeRankTolerance * step) {
        if (rhs <= plane.tol) return Meets::kNot;  // along the ridge, or outside the facet
        taus.push_back(NAN);
        continue;
      }
      taus.push_back(rhs / s);
      if (s < 0.0) edge.lo = std::max(edge.lo, rhs / s);
      if (s > 0.0) edge.hi = std::min(edge.hi, rhs / s);
    }
    if (!std::isfinite(edge.lo) || !std::isfinite(edge.hi)) return Meets::kNot;
    const double length = (edge.hi - edge.lo) * step;
    if (length < -plane.tol) return Meets::kNot;
    edge.exits.clear();
    for (size_t q = 0; q < ridges.size(); ++q) {
      if (ridges[q].normal.dot(dz) > 0.0 && (edge.hi - taus[q]) * step <= plane.tol) edge.exits.push_back(ridges[q]);
    }
    return length > plane.tol ? Meets::kEdge : Meets::kPoint;
  }

  /** The ridges of facet frame.f (only those whose other side is not found
   * yet, when `open_only`); a product facet's without their normals unless
   * `with_normals`. */
  bool Ridges(FacetFrame& frame, std::vector<Ridge>& ridges, bool with_normals, bool open_only = false) {
    const int f = frame.f;
    const int* number = tables_.ridge_of.data() + tables_.first_ridge[f];
    auto open = [&] { return !open_only || tables_.sides[*number++][1] < 0; };
    if (tables_.degenerate_of[f] >= 0) {
      for (const Ridge& ridge : tables_.degenerate_ridges[tables_.degenerate_of[f]]) {
        if (open()) ridges.push_back(ridge);
      }
      return true;
    }
    std::array<LegFace*, kMaxSummands>& faces = frame.faces;
    faces = tables_.facet_faces[f];
    ForEachProductRidge(tables_.faces.key(f), faces, [&](const FaceKey& R, std::uint64_t sum, int i) {
      if (open()) ridges.push_back(Ridge{R, Vec6::Zero(), i, sum});
    });
    if (with_normals) {
      for (Ridge& ridge : ridges) {
        if (!RidgeNormal(frame, ridge)) return false;
      }
    }
    return true;
  }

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
  bool RidgeNormal(FacetFrame& frame, Ridge& ridge) {
    if (ridge.pending < 0) return true;
    const int i = ridge.pending;
    const Mask F = frame.faces[i]->mask, T = ridge.face.masks[i];
    std::array<LegFace*, kMaxSummands> faces = frame.faces;
    faces[i] = &Face(i, T);
    Columns6 M = Directions(faces, 1);
    M.col(M.cols() - 1) = tables_.normals[frame.f];
    Vec6 d = W_[i].col(std::countr_zero(F & ~T)) - W_[i].col(std::countr_zero(T));
    const double length = d.norm();
    if (!OrthogonaliseAgainst(M, d) || !(d.norm() > kRelativeRankTolerance * length)) {
      return Fail("a ridge of a product facet has no normal");
    }
    ridge.normal = -d.normalized();
    ridge.pending = -1;
    return true;
  }

  /** The spanning directions of faces S_i (one per summand), summand by
   * summand, and `extra` columns more for the caller. */
  Columns6 Directions(const std::array<LegFace*, kMaxSummands>& faces, int extra = 0) const {
    int dims = 0;
    for (int i = 0; i < L_; ++i) dims += faces[i]->dim;
    Columns6 M(6, dims + extra);
    for (int i = 0, column = 0; i < L_; ++i) {
      const LegFace& face = *faces[i];
      for (int t = 1; t <= face.dim; ++t) M.col(column++) = W_[i].col(face.span[t]) - W_[i].col(face.span[0]);
    }
    return M;
  }

  /** The orthonormal basis (padded to 6 rows) of the span of face S's
   * directions. */
  Basis6 FaceBasis(const FaceKey& S) {
    SpanCounter span(k_, kRelativeRankTolerance);
    AddDirections(S, span);
    Basis6 B(6, span.rank());
    for (int q = 0; q < span.rank(); ++q) B.col(q) = Vector(span, q, k_);
    return B;
  }

  /** The faces S_i of a face as the summands of a walk in the coordinates
   * of the orthonormal columns B, which span the directions of the faces of
   * the summands in `legs` (a set of summand numbers); every other summand
   * is one point of its face. To tables_.sub_summands, with
   * tables_.sub_members[i] listing the points kept. */
  void FaceSummands(const FaceKey& S, unsigned legs, const Basis6& B) {
    facet_basis_ = B;
    std::vector<std::vector<int>>& members = tables_.sub_members;
    std::vector<PointSummand>& summands = tables_.sub_summands;
    members.resize(L_);
    summands.resize(L_);
    for (int i = 0; i < L_; ++i) {
      const bool kept = (legs >> i) & 1;
      const Mask face = kept ? S.masks[i] : S.masks[i] & (~S.masks[i] + 1);  // else its first point
      members[i].clear();
      summands[i].facets.clear();
      std::array<int, kMaxSummandVertices> position{};
      for (Mask m = face; m; m &= m - 1) {
        position[std::countr_zero(m)] = static_cast<int>(members[i].size());
        members[i].push_back(std::countr_zero(m));
      }
      summands[i].points.resize(B.cols(), static_cast<Eigen::Index>(members[i].size()));
      for (size_t c = 0; c < members[i].size(); ++c) {
        summands[i].points.col(static_cast<Eigen::Index>(c)) = B.transpose() * W_[i].col(members[i][c]);
      }
      if (!kept) continue;
      for (Mask T : FaceFacets(i, Face(i, face))) {
        Mask local = 0;
        for (Mask m = T; m; m &= m - 1) local |= Mask{1} << position[std::countr_zero(m)];
        summands[i].facets.push_back(local);
      }
    }
  }

  /** The walk over face S's summand faces (those of `legs`, the others as
   * points) in the coordinates B, sharing the memo; its summands' members
   * are in tables_.sub_members. */
  FacetWalk SubWalk(const FaceKey& S, unsigned legs, const Basis6& B) {
    FaceSummands(S, legs, B);
    std::vector<std::vector<int>>& global = tables_.sub_global;
    global.resize(L_);
    for (int i = 0; i < L_; ++i) {
      global[i].clear();
      for (int local : tables_.sub_members[i]) global[i].push_back(global_[i][local]);
    }
    return FacetWalk(tables_.sub_summands, memo_, &global, to_top_ * facet_basis_.topRows(k_), depth_ + 1);
  }

  /** Ridges of a facet whose summand faces are not independent
   * (EnumeratedRidges), remembered for the translates of its face. */
  bool DegenerateRidges(const FaceKey& S, const Vec6& u, std::vector<Ridge>& ridges) {
    // Keyed without the summands whose face is one point: the face is then a
    // translate of every face with the same others, and so are its ridges,
    // which keep those points.
    FaceKey points, global = ToGlobal(S);
    for (int i = 0; i < L_; ++i) {
      if (std::has_single_bit(S.masks[i])) points.masks[i] = S.masks[i], global.masks[i] = 0;
    }
    if (const auto known = memo_->find(global); known != memo_->end()) {
      for (const KnownRidge& ridge : known->second) {
        Vec6 r = Vec6::Zero();
        r.head(k_) = to_top_.transpose() * ridge.normal.head(to_top_.rows());
        FaceKey face = ToLocal(ridge.face);
        for (int i = 0; i < L_; ++i) face.masks[i] |= points.masks[i];
        ridges.push_back({face, r.normalized()});
      }
      return true;
    }
    const size_t first = ridges.size();
    if (!EnumeratedRidges(S, u, ridges)) return false;
    std::vector<KnownRidge> known;
    for (size_t q = first; q < ridges.size(); ++q) {
      Vec6 top = Vec6::Zero();
      top.head(to_top_.rows()) = to_top_ * ridges[q].normal.head(k_);
      FaceKey face = ToGlobal(ridges[q].face);
      for (int i = 0; i < L_; ++i) face.masks[i] = points.masks[i] ? 0 : face.masks[i];
      known.push_back({face, top});
    }
    memo_->emplace(global, std::move(known));
    return true;
  }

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
  bool EnumeratedRidges(const FaceKey& S, const Vec6& u, std::vector<Ridge>& ridges) {
    // The faces of dimension ≥ 1 of each S_i (a point adds no direction),
    // and how many directions the summands from i on can add at most.
    thread_local std::array<std::vector<LegFace*>, kMaxSummands> choices;  // deque elements: they stay put
    std::array<int, kMaxSummands + 1> room{};
    for (int i = L_ - 1; i >= 0; --i) {
      std::vector<LegFace*>& faces = choices[i];
      faces.clear();
      LegFace& whole = Face(i, S.masks[i]);
      if (whole.dim > 0) faces.push_back(&whole);
      for (size_t next = 0; next < faces.size(); ++next) {
        if (faces[next]->dim < 2) continue;
        for (Mask T : FaceFacets(i, *faces[next])) {
          LegFace* sub = &Face(i, T);
          if (std::find(faces.begin(), faces.end(), sub) == faces.end()) faces.push_back(sub);
        }
      }
      room[i] = room[i + 1] + whole.dim;
    }
    // The ridges found, numbered by face (the first choice's normal, or an
    // exact one's), with whether that choice was exactly the ridge's faces
    // (else its normal is snapped to them).
    thread_local InternTable<FaceKey, FaceKeyHash> seen;
    thread_local std::vector<Ridge> found;
    thread_local std::vector<bool> exact;
    seen.Clear();
    found.clear();
    exact.clear();
    std::array<const LegFace*, kMaxSummands> chosen{};
    // In all 6 coordinates (zero from k on), so that the leaf's loops have
    // a fixed length.
    SpanCounter span(6, kRelativeRankTolerance);
    span.Add(u);
    // The normals found, by a hash of their truncation to multiples of 2⁻³⁰:
    // a ridge whose faces are not independent is found again from every
    // basis among its faces, and a choice that gives its normal again (to
    // 10⁻¹²) stops there.
    thread_local HashSlots by_normal;
    by_normal.Clear();
    auto normal_hash = [](const Vec6& r) {
      std::uint64_t h = 0;
      for (int d = 0; d < 6; ++d) {
        h = h * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(static_cast<std::int64_t>(r[d] * 0x1p30));
      }
      return FaceKeyHash::Mix(h);
    };
    auto known = [&](const Vec6& r) {
      bool again = false;
      by_normal.Probe(normal_hash(r), [&](int id) {
        again = (found[id].normal - r).lpNorm<Eigen::Infinity>() <= 1e-12;
        return again;
      });
      return again;
    };
    // At k − 1 dimensions spanned: the choice's normal and what it picks.
    auto leaf = [&](int used) {
      // The unit vector e_j with the longest part off the span (of
      // squared length ≥ 1/k) leaves r, normal to the span.
      Vec6 off = Vec6::Ones();
      for (int q = 0; q < k_ - 1; ++q) off -= Eigen::Map<const Vec6>(span.basis_vector(q)).cwiseAbs2();
      const int axis = static_cast<int>(std::max_element(off.data(), off.data() + k_) - off.data());
      Vec6 r = Vec6::Unit(axis);
      for (int q = 0; q < k_ - 1; ++q) {
        const Eigen::Map<const Vec6> b(span.basis_vector(q));
        r -= b[axis] * b;
      }
      r.normalize();
      // Heights along r; the chosen summands first, as most choices fail on
      // one of them: G_i lies on the face r (up) or −r (down) picks.
      double h[kMaxSummands][kMaxSummandVertices];
      std::array<double, kMaxSummands> best, worst;
      auto heights = [&](int i) {
        best[i] = -INFINITY, worst[i] = INFINITY;
        for (Mask m = S.masks[i]; m; m &= m - 1) {
          const int j = std::countr_zero(m);
          h[i][j] = W_[i].col(j).dot(r);
          best[i] = std::max(best[i], h[i][j]);
          worst[i] = std::min(worst[i], h[i][j]);
        }
      };
      bool up = true, down = true;
      for (int i = 0; i < used; ++i) {
        if (!chosen[i]) continue;
        heights(i);
        double low = INFINITY, high = -INFINITY;
        for (Mask m = chosen[i]->mask; m; m &= m - 1) {
          low = std::min(low, h[i][std::countr_zero(m)]);
          high = std::max(high, h[i][std::countr_zero(m)]);
        }
        up = up && low >= best[i] - tol_[i];
        down = down && high <= worst[i] + tol_[i];
        if (!up && !down) return;
      }
      up = up && !known(r);
      down = down && !known(-r);
      if (!up && !down) return;
      for (int i = 0; i < L_; ++i) {
        if (i >= used || !chosen[i]) heights(i);
      }
      for (const double sign : {1.0, -1.0}) {
        if (!(sign > 0 ? up : down)) continue;
        // The ridge's faces; exact when they are the chosen faces, and the
        // others single points.
        FaceKey face;
        bool is_exact = true;
        for (int i = 0; i < L_; ++i) {
          const double floor = sign * (sign > 0 ? best[i] : worst[i]) - tol_[i];
          for (Mask m = S.masks[i]; m; m &= m - 1) {
            const int j = std::countr_zero(m);
            face.masks[i] |= static_cast<Mask>(sign * h[i][j] >= floor) << j;
          }
          is_exact = is_exact &&
                     (i < used && chosen[i] ? face.masks[i] == chosen[i]->mask : std::has_single_bit(face.masks[i]));
        }
        const auto [id, inserted] = seen.Insert(face);
        if (inserted) {
          found.push_back({face, sign * r});
          exact.push_back(is_exact);
          by_normal.Put(normal_hash(sign * r), id);
        } else if (is_exact && !exact[id]) {
          found[id].normal = sign * r;
          exact[id] = true;
        }
      }
    };
    auto choose = [&](auto& self, int i) -> void {
      const int rank = span.rank();
      if (rank == k_ - 1) return leaf(i);
      const int need = k_ - 1 - rank;
      if (room[i] < need) return;
      chosen[i] = nullptr;
      if (room[i + 1] >= need) self(self, i + 1);
      for (const LegFace* face : choices[i]) {
        // The summands after i must be able to add what this face leaves.
        if (face->dim > need || face->dim + room[i + 1] < need) continue;
        bool independent = true;
        for (int t = 1; t <= face->dim && independent; ++t) {
          independent = span.Add(Vec6(W_[i].col(face->span[t]) - W_[i].col(face->span[0])));
        }
        if (independent) {
          chosen[i] = face;
          self(self, i + 1);
        }
        span.Truncate(rank);
      }
      chosen[i] = nullptr;
    };
    choose(choose, 0);
    for (size_t c = 0; c < found.size(); ++c) {
      Ridge& ridge = found[c];
      if (!exact[c]) {
        SpanCounter own(k_, kRelativeRankTolerance);
        own.Add(u);
        AddDirections(ridge.face, own);
        if (own.rank() != k_ - 1) return Fail("a ridge found in a degenerate facet does not have one dimension less");
        for (int q = 0; q < k_ - 1; ++q) {
          const Vec6 e = Vector(own, q, k_);
          ridge.normal -= ridge.normal.dot(e) * e;
        }
        ridge.normal.normalize();
      }
      ridges.push_back(ridge);
    }
    return true;
  }
  FaceKey ToGlobal(const FaceKey& S) const {
    FaceKey key;
    for (int i = 0; i < L_; ++i) {
      for (Mask m = S.masks[i]; m; m &= m - 1) key.masks[i] |= Mask{1} << global_[i][std::countr_zero(m)];
    }
    return key;
  }

  FaceKey ToLocal(const FaceKey& global) const {
    FaceKey key;
    for (int i = 0; i < L_; ++i) {
      for (size_t local = 0; local < global_[i].size(); ++local) {
        key.masks[i] |= ((global.masks[i] >> global_[i][local]) & 1) << local;
      }
    }
    return key;
  }

  /** Every sum of one member of each S_i. */
  std::vector<VertexKey> MemberKeys(const FaceKey& S) const {
    std::vector<VertexKey> keys(1, VertexKey{});
    for (int i = 0; i < L_; ++i) {
      std::vector<VertexKey> next;
      for (const VertexKey& key : keys) {
        for (Mask m = S.masks[i]; m; m &= m - 1) {
          VertexKey extended = key;
          extended[i] = static_cast<std::uint8_t>(std::countr_zero(m));
          next.push_back(extended);
        }
      }
      keys = std::move(next);
    }
    return keys;
  }

  /** Snaps u to the facet of its support face S — the part of u orthogonal
   * to S's directions, normalised — and returns that facet's number (new or
   * known), keyed by the support face of the snapped normal; −1 when S or
   * that face does not span a hyperplane. */
  int AddFacet(Vec6 u, const FaceKey& S) {
    std::array<LegFace*, kMaxSummands> faces{};  // deque elements: they stay put
    int dims = 0;
    for (int i = 0; i < L_; ++i) faces[i] = &Face(i, S.masks[i]), dims += faces[i]->dim;
    if (dims == k_ - 1) {
      // Usually: then the k − 1 spanning directions must be independent.
      if (!OrthogonaliseAgainst(Directions(faces), u)) return -1;
    } else {
      SpanCounter span(k_, kRelativeRankTolerance);
      AddDirections(S, span);
      if (span.rank() != k_ - 1) return -1;
      for (int q = 0; q < k_ - 1; ++q) {
        const Vec6 e = Vector(span, q, k_);
        u -= u.dot(e) * e;
      }
    }
    const double length = u.norm();
    if (!(length > 0.0)) return -1;
    u /= length;
    double value = 0.0;
    const FaceKey face = Support(u, &value);
    if (!(face == S)) {
      SpanCounter other(k_, kRelativeRankTolerance);
      AddDirections(face, other);
      if (other.rank() != k_ - 1) return -1;
    }
    return Record(face, u, value, face == S ? &faces : nullptr);
  }

  /** Facet `face` (unit normal u, support value `value`): its number, new
   * or known; −1 (with message()) when a new degenerate facet's ridges
   * cannot be found. A new facet's ridges go into the ridge table with it
   * on one side; a degenerate facet's are enumerated now (DegenerateRidges),
   * and kept for their normals. */
  int Record(const FaceKey& face, const Vec6& u, double value,
             const std::array<LegFace*, kMaxSummands>* known_faces = nullptr) {
    const auto [f, inserted] = tables_.faces.Insert(face);
    if (!inserted) return f;
    tables_.normals.push_back(u);
    tables_.values.push_back(value);
    tables_.degenerate_of.push_back(-1);
    tables_.first_ridge.push_back(static_cast<int>(tables_.ridge_of.size()));
    // Deque elements, which stay put; the reference into the table is used
    // before any facet is added.
    std::array<LegFace*, kMaxSummands>& faces = tables_.facet_faces.emplace_back();
    int dims = 0;
    for (int i = 0; i < L_; ++i) {
      faces[i] = known_faces ? (*known_faces)[i] : &Face(i, face.masks[i]);
      dims += faces[i]->dim;
    }
    if (dims == k_ - 1) {
      ForEachProductRidge(
          face, faces, [&](const FaceKey& R, std::uint64_t sum, int) { tables_.ridge_of.push_back(Side(R, sum, f)); });
      return f;
    }
    if (tables_.degenerate_count == static_cast<int>(tables_.degenerate_ridges.size())) {
      tables_.degenerate_ridges.emplace_back();
    }
    tables_.degenerate_of[f] = tables_.degenerate_count++;
    std::vector<Ridge>& ridges = tables_.degenerate_ridges[tables_.degenerate_of[f]];
    ridges.clear();
    if (!DegenerateRidges(face, u, ridges)) {
      broken_ = true;
      return -1;
    }
    for (Ridge& ridge : ridges) {
      ridge.sum = FaceKeyHash::Sum(ridge.face);
      tables_.ridge_of.push_back(Side(ridge.face, ridge.sum, f));
    }
    return f;
  }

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

/** kOk when the walk takes these summands, else why not: kUnsupported for
 * too many summands or vertices, kEmpty for an empty summand. */
ConversionStatus CheckSummands(const std::vector<Summand>& summands, std::string& message) {
  if (summands.empty() || static_cast<int>(summands.size()) > kMaxSummands) {
    message = "the structured sum takes 1 to " + std::to_string(kMaxSummands) + " summands, not " +
              std::to_string(summands.size());
    return ConversionStatus::kUnsupported;
  }
  for (size_t i = 0; i < summands.size(); ++i) {
    const Eigen::Index n = summands[i].vertices.cols();
    if (n == 0) {
      message = "summand " + std::to_string(i) + " is empty";
      return ConversionStatus::kEmpty;
    }
    if (n > kMaxSummandVertices) {
      message = "summand " + std::to_string(i) + " has " + std::to_string(n) + " vertices, more than " +
                std::to_string(kMaxSummandVertices);
      return ConversionStatus::kUnsupported;
    }
  }
  return ConversionStatus::kOk;
}

/** The summands G_i Q_i as the walk's: mapped points, facets as vertex sets. */
std::vector<PointSummand> PointSummands(const std::vector<Summand>& summands) {
  std::vector<PointSummand> points;
  for (const Summand& summand : summands) {
    PointSummand p{summand.G * summand.vertices, {}};
    for (const std::vector<int>& facet : summand.facet_vertices) {
      Mask m = 0;
      for (int v : facet) m |= Mask{1} << v;
      p.facets.push_back(m);
    }
    points.push_back(std::move(p));
  }
  return points;
}

}  // namespace

Conversion StructuredMinkowskiSum(const std::vector<Summand>& summands, bool with_vertices) {
  Conversion out;
  out.diagnostics.backend = "structured";
  out.status = CheckSummands(summands, out.diagnostics.message);
  if (out.status == ConversionStatus::kEmpty) {
    out.h_rep = HPolytope::MakeEmpty(6);
    out.v_rep = VPolytope::MakeEmpty(6);
  }
  if (out.status != ConversionStatus::kOk) return out;
  FacetWalk walk(PointSummands(summands));
  if (!walk.Walk()) {
    out.status = ConversionStatus::kNumericalFailure;
    out.diagnostics.message = walk.message();
    return out;
  }
  const int m = walk.num_facets();
  Eigen::MatrixXd A(m, 6);
  Eigen::VectorXd b(m);
  for (int f = 0; f < m; ++f) {
    A.row(f) = walk.AmbientNormal(f).transpose();
    b[f] = walk.value(f) + A.row(f).dot(walk.offset());
  }
  const Eigen::MatrixXd C = walk.complement().transpose();
  const Eigen::VectorXd d = C * walk.offset();
  out.h_rep = HPolytope(std::move(A), std::move(b), C, d);
  out.status = ConversionStatus::kOk;
  if (!with_vertices) return out;

  std::unordered_map<VertexKey, int, VertexKeyHash> vertex_index;
  std::vector<VertexKey> vertices;
  std::vector<VertexKey> keys;
  auto index_of = [&](const VertexKey& key) {
    auto [it, inserted] = vertex_index.try_emplace(key, static_cast<int>(vertices.size()));
    if (inserted) vertices.push_back(key);
    return it->second;
  };
  if (walk.dimension() == 0) index_of(VertexKey{});
  out.incidence.facet_vertices.resize(m);
  for (int f = 0; f < m; ++f) {
    if (!walk.FacetVertexKeys(f, keys)) {
      out.status = ConversionStatus::kNumericalFailure;
      out.diagnostics.message = walk.message();
      return out;
    }
    std::vector<int>& on = out.incidence.facet_vertices[f];
    for (const VertexKey& key : keys) on.push_back(index_of(key));
    std::sort(on.begin(), on.end());
  }
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(vertices.size()));
  for (size_t c = 0; c < vertices.size(); ++c) {
    for (size_t i = 0; i < summands.size(); ++i) {
      V.col(static_cast<Eigen::Index>(c)) += summands[i].G * summands[i].vertices.col(vertices[c][i]);
    }
  }
  out.v_rep = VPolytope(std::move(V));
  return out;
}

PlaneSection StructuredPlaneSection(const std::vector<Summand>& summands, const Eigen::Matrix<double, 6, 1>& w0,
                                    const Eigen::Matrix<double, 6, 2>& M, const Eigen::Matrix<double, 6, 1>& normal) {
  PlaneSection out;
  out.status = CheckSummands(summands, out.message);
  if (out.status != ConversionStatus::kOk) return out;
  FacetWalk walk(PointSummands(summands));
  // A sum of full dimension: its basis is 6 × 6 and orthonormal.
  const Basis6& B = walk.basis();
  std::vector<int> facets;
  std::vector<Eigen::Vector2d> corners;
  if (walk.dimension() != 6 || !walk.WalkSection(Vec6(B.transpose() * (w0 - walk.offset())), B.transpose() * M,
                                                 Vec6(B.transpose() * normal), facets, corners)) {
    out.status = ConversionStatus::kNumericalFailure;
    out.message = walk.dimension() != 6 ? "the sum is not of full dimension" : walk.message();
    return out;
  }
  const Eigen::Index m = static_cast<Eigen::Index>(facets.size());
  out.A.resize(m, 6);
  out.b.resize(m);
  out.corners.resize(2, m);
  for (Eigen::Index e = 0; e < m; ++e) {
    out.A.row(e) = walk.AmbientNormal(facets[e]).transpose();
    out.b[e] = walk.value(facets[e]) + out.A.row(e).dot(walk.offset());
    out.corners.col(e) = corners[e];
  }
  return out;
}

Conversion GenericMinkowskiSum(const std::vector<Eigen::Matrix<double, 6, 3>>& G,
                               const std::vector<VPolytope>& summands, const ConversionBackend& backend) {
  ACTPOLY_DEMAND(G.size() == summands.size());
  Eigen::MatrixXd points = Eigen::MatrixXd::Zero(6, 1);
  Eigen::MatrixXd rays(6, 0);
  for (size_t i = 0; i < summands.size(); ++i) {
    const Eigen::MatrixXd mapped = G[i] * summands[i].vertices();
    Eigen::MatrixXd next(6, points.cols() * mapped.cols());
    for (Eigen::Index a = 0; a < points.cols(); ++a) {
      for (Eigen::Index c = 0; c < mapped.cols(); ++c) next.col(a * mapped.cols() + c) = points.col(a) + mapped.col(c);
    }
    points = std::move(next);
    const Eigen::MatrixXd mapped_rays = G[i] * summands[i].rays();
    rays.conservativeResize(6, rays.cols() + mapped_rays.cols());
    rays.rightCols(mapped_rays.cols()) = mapped_rays;
  }
  Conversion out = backend.ToHRepresentation(VPolytope(std::move(points), std::move(rays)));
  out.diagnostics.backend = "generic_" + backend.name();
  return out;
}

// Calls visit(n, subset) with the unit normal n (its first k entries; the
// rest are zero) of the span of every (k−1)-subset of the columns of
// `padded` (k ≤ 6 rows of coordinates, zeros below) that has rank k − 1. Depth first over the subsets in lexicographic
// order, keeping at depth t an orthonormal basis Q_t (the first k − t
// columns) of the orthogonal complement of the t chosen columns: a column g
// with coordinates p = Q_tᵀg enters by a Householder reflection that maps p
// onto its first axis, whose other columns form Q_{t+1}. A column with
// ‖p‖ ≤ tol‖g‖ adds no rank, and every subset through it is skipped at
// once. At depth k − 1 the single column of Q is the normal.
template <typename Visit>
void ForEachHyperplane(const Eigen::Matrix<double, 6, Eigen::Dynamic>& padded, int k, const Eigen::VectorXd& lengths,
                       Visit&& visit) {
  const int m = static_cast<int>(padded.cols());
  std::array<Eigen::Matrix<double, 6, 6>, 7> Q;
  for (Eigen::Matrix<double, 6, 6>& q : Q) q.setZero();
  Q[0].topLeftCorner(k, k).setIdentity();
  auto descend = [&](auto&& self, int depth, int first, Mask chosen) -> void {
    if (depth == k - 1) {
      visit(Vec6(Q[depth].col(0)), chosen);
      return;
    }
    const int width = k - depth;
    // Leave enough columns after this one to fill the subset.
    for (int j = first; j <= m - (k - 1 - depth); ++j) {
      Vec6 p = Vec6::Zero();
      for (int c = 0; c < width; ++c) p[c] = Q[depth].col(c).dot(padded.col(j));
      const double norm = p.norm();
      if (norm <= kRelativeRankTolerance * lengths[j]) continue;
      // v = p + sign(p₀)‖p‖e₀; Q H = Q − 2 (Q v) vᵀ / vᵀv; drop column 0.
      Vec6 v = p;
      v[0] += p[0] >= 0.0 ? norm : -norm;
      Vec6 Qv = Vec6::Zero();
      for (int c = 0; c < width; ++c) Qv += v[c] * Q[depth].col(c);
      const double scale = 2.0 / v.squaredNorm();
      for (int c = 1; c < width; ++c) Q[depth + 1].col(c - 1) = Q[depth].col(c) - (scale * v[c]) * Qv;
      self(self, depth + 1, j + 1, chosen | Mask{1} << j);
    }
  };
  descend(descend, 0, 0, 0);
}

Conversion ZonotopeHRepresentation(const Eigen::MatrixXd& generators, const Eigen::VectorXd& center) {
  ACTPOLY_DEMAND(generators.rows() == 6 && center.size() == 6 && generators.cols() <= 64);
  Conversion out;
  out.diagnostics.backend = "zonotope";
  const SpanBasis hull = Span(generators, 6);
  const int k = hull.rank;
  const Eigen::Index m = generators.cols();
  const Eigen::MatrixXd basis = hull.Q.leftCols(k);
  const Eigen::MatrixXd W = basis.transpose() * generators;
  const Eigen::VectorXd lengths = W.colwise().norm();
  // The generators in a 6-row copy padded with zeros below row k, so that
  // normals (Vec6, zero below row k) need no heap.
  Eigen::Matrix<double, 6, Eigen::Dynamic> padded = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, m);
  padded.topRows(k) = W;
  std::vector<Vec6> normals;
  std::unordered_set<Mask> seen;
  normals.reserve(256);
  seen.reserve(1024);
  // A hyperplane is keyed by the generators it contains (the subset that
  // spans it, and any other within tolerance).
  auto consider = [&](const Vec6& n, Mask subset) {
    Mask in_plane = subset;
    for (Eigen::Index j = 0; j < m; ++j) {
      if ((subset >> j & 1) == 0 && std::abs(n.dot(padded.col(j))) <= kRelativeIncidenceTolerance * lengths[j]) {
        in_plane |= Mask{1} << j;
      }
    }
    if (seen.insert(in_plane).second) normals.push_back(n);
  };
  if (k == 1) {
    consider(Vec6::Unit(0), 0);
  } else if (k > 1) {
    ForEachHyperplane(padded, k, lengths, consider);
  }
  // Facet pair f: ±aᵀx ≤ ±aᵀc + Σ_j |nᵀw_j|, a = basis n.
  const Eigen::Index count = static_cast<Eigen::Index>(normals.size());
  Eigen::MatrixXd N(k, count);
  for (Eigen::Index f = 0; f < count; ++f) N.col(f) = normals[f].head(k);
  const Eigen::MatrixXd normals_W = basis * N;
  const Eigen::VectorXd reach = (N.transpose() * W).cwiseAbs().rowwise().sum();
  const Eigen::VectorXd offset = normals_W.transpose() * center;
  Eigen::MatrixXd A(2 * count, 6);
  Eigen::VectorXd b(2 * count);
  for (Eigen::Index f = 0; f < count; ++f) {
    A.row(2 * f) = normals_W.col(f).transpose();
    b[2 * f] = offset[f] + reach[f];
    A.row(2 * f + 1) = -normals_W.col(f).transpose();
    b[2 * f + 1] = -offset[f] + reach[f];
  }
  const Eigen::MatrixXd C = hull.Q.rightCols(6 - k).transpose();
  const Eigen::VectorXd d = C * center;
  out.h_rep = HPolytope(std::move(A), std::move(b), C, d);
  out.status = ConversionStatus::kOk;
  return out;
}

}  // namespace actpoly::internal
