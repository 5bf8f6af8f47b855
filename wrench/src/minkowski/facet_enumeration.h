#pragma once

// The facets of a full-dimensional Σ_i G_i Q_i (Q_i ⊂ R³) from choices of
// the summands' faces, each decided exactly: every choice (the
// enumeration), or those the exact walk (exact_walk.h) asks about, with the
// ridges of a facet from the choices within it.

#include <Eigen/Core>
#include <array>
#include <bit>
#include <string>
#include <unordered_map>
#include <vector>

#include "actpoly/wrench/internal/minkowski_sum.h"
#include "exact_rows.h"
#include "exact_summand.h"
#include "face_key.h"
#include "filtered_normal.h"
#include "hash_table.h"
#include "known_normals.h"

namespace actpoly::internal::minkowski {

/** What deciding choices may spend, so that no sum takes more than about
 * ten seconds: choices of faces (an enumeration of every choice of HyQ's
 * makes 174 000, about 0.1 s; with 16-edge cones 5.7 million, 6 s), those
 * decided in rational arithmetic (up to some 30 µs each) and rows checked for
 * exact dependence (about 5 µs each). `filter_margin` scales the floating
 * and double-double decisions' error bounds (a test raises it to send more
 * of them to the slower routes, which must not change the result). */
struct EnumerationLimits {
  double max_leaves = 1e7;
  long long max_exact_leaves = 20000;
  long long max_rank_checks = 100000;
  double filter_margin = 1.0;
};

/** A facet: each summand's face on it (its points), the unit outward
 * normal, the support value (normal·x ≤ value on the sum), whether the
 * faces' dimensions add up to five (a product facet: every sum of their
 * vertices is a vertex of the sum), and the options of a choice that
 * proved it (FacetEnumeration::Option numbers: faces whose rows span its
 * directions). A facet's ridge (FacetEnumeration::Ridges) is described
 * alike: its normal within the facet, four for five. */
struct EnumeratedFacet {
  FaceKey face;
  Vec6 normal;
  double value = 0.0;
  bool product = false;
  std::array<int, kMaxSummands> choice{};
};

/**
 * A facet of the sum has faces S_i whose directions span a hyperplane; some
 * faces T_i ⊆ S_i (a point, an edge, a 2-face or the whole Q_i) have
 * dimensions adding up to five and independent directions. So every facet
 * normal is the null vector n of five rows G_i e (e the T_i's spanning
 * directions) for some choice of faces, one per summand, with each T_i on
 * the support face of Q_i at G_iᵀn (or −n): the enumeration tries every
 * choice and keeps those that pass, keyed by their support faces.
 *
 * Each choice's normal comes from its own five rows (no error carried from
 * choice to choice) and is decided in floating point when every comparison
 * clears an error bound (1024 ε over the rows' conditioning — a lower bound
 * on their least singular value — times the summand's extent and distance
 * from the origin), else in double-double, else in rational arithmetic
 * (FilteredNormal); a row nearly in the span of the rows before it is
 * checked for exact dependence. The result is the exact sum of the
 * summands as their inequalities give them (ExactSummandFaces). The
 * enumeration of every choice is the tests' reference; the exact walk
 * (exact_walk.h) decides only the choices at each ridge.
 */
class FacetEnumeration {
 public:
  FacetEnumeration() = default;
  FacetEnumeration(const std::vector<Summand>& summands, const EnumerationLimits& limits = {}) {
    Reset(summands, limits);
  }
  /** Starts over on `summands`, no facet found, keeping the tables'
   * memory (a workspace's enumeration, sum after sum). */
  void Reset(const std::vector<Summand>& summands, const EnumerationLimits& limits = {});

  /** A face T_i of one summand that a choice may take: its points, its
   * dimension and its spanning directions G_i e as unit rows. Option 0 of
   * each summand is "a point": whichever vertex is alone on the support
   * face at the choice's normal. */
  struct Option {
    Mask points = 0;
    int dim = 0;
    std::array<int, 4> span{};
    std::array<Vec6, 3> rows;
    std::array<Integer6, 3> exact_rows;
    std::array<DoubleDouble6, 3> approx_rows;  // exact_rows in double-double
  };

  /** Finds every facet, or stops once `goal` facets are found (0: none
   * stops it, and the choices must be within max_leaves); false (with
   * message()) when the sum is not of full dimension or a limit is
   * reached. */
  bool Run(std::size_t goal = 0);

  /** Whether the sum can be decided here: every summand a bounded polytope
   * of dimension three, the sum of full dimension (else message()). */
  bool Check();

  /** Decides one choice of faces, `options[i]` summand i's (their
   * dimensions adding up to five), as the enumeration decides each of its
   * own: the facets it proves go into facets(), and their numbers into
   * found(). False only when a budget is reached (message()). */
  bool Decide(const std::array<int, kMaxSummands>& options);
  /** The facets the last Decide proved (none, one, or n and −n). */
  const std::vector<int>& found() const { return found_; }

  /** The ridges of facet f, by the same enumeration within its faces (the
   * options inside them, four rows, the facet's normal a fixed fifth):
   * each one's faces, outward normal within the facet and a choice of
   * faces whose rows span it. False only when a budget is reached. */
  bool Ridges(int f, std::vector<EnumeratedFacet>& ridges);

  int num_summands() const { return static_cast<int>(parts_.size()); }
  const std::vector<Option>& options(int i) const { return parts_[i].options; }
  /** The options of summand i one dimension above a face and containing
   * it: the face of `option`, or the vertex T when that is a point. */
  const std::vector<int>& Covering(int i, int option, Mask T) const {
    const Part& part = parts_[i];
    return part.options[option].dim == 0 ? part.vertex_covering[std::countr_zero(T)] : part.covering[option];
  }
  /** Summand i's option with vertex set m: 0 for a single vertex, −1 when
   * m is no face. */
  int OptionOf(int i, Mask m) const;
  /** G_i x_v (the exact vertex to the nearest doubles). */
  Vec6 Point(int i, int v) const { return parts_[i].G * parts_[i].faces.points.col(v); }

  const std::string& message() const { return message_; }
  const std::vector<EnumeratedFacet>& facets() const { return facets_; }
  long long leaves() const { return leaves_; }
  /** Choices floating point could not decide, and those of them that
   * needed rational arithmetic. */
  long long refined_leaves() const { return refined_leaves_; }
  long long exact_leaves() const { return exact_leaves_; }
  /** Rows checked for exact dependence on those before them. */
  long long rank_checks() const { return rank_checks_; }

  /** The vertices of the sum (one point per summand) and each facet's
   * vertices (indices into `keys`). */
  void Vertices(std::vector<VertexKey>& keys, std::vector<std::vector<int>>& on_facet);

  /** The points Σ_i G_i x_i of vertex keys (x_i the vertices of the exact
   * summands, to the nearest double), one column each. */
  Eigen::MatrixXd Points(const std::vector<VertexKey>& keys) const;

 private:
  /** G_i (x_v − x_t), a positive integer multiple, and in double-double. */
  struct Difference {
    Integer6 exact;
    DoubleDouble6 approx;
  };
  struct Part {
    Eigen::Matrix<double, 6, 3> G;
    ExactSummand faces;
    std::vector<Option> options;  // options[0]: a point
    // The options one dimension above each option's face, and each
    // vertex's, that contain it.
    std::vector<std::vector<int>> covering, vertex_covering;
    double extent = 0.0;
    std::vector<Integer6> lifted;                      // G x_v as M_v / d_v, M_v integer
    std::vector<mpz_class> denominators;               // d_v > 0
    std::vector<std::vector<Difference>> differences;  // made when first needed
  };

  /** A kept facet normal's error (each entry) at most: FilteredNormal
   * keeps a floating one from rows of conditioning 1e-4 or more (some units
   * of ε over that). */
  static constexpr double kKeptNormalError = 1e-10;

  bool Fail(const std::string& why) {
    message_ = why;
    return false;
  }
  double CountLeaves() const;
  bool Descend(int i, int rows);
  /** Adds option chosen_[i]'s rows to Q_ from column `rows`: false when a
   * row is exactly dependent on those before it (or over a budget, with
   * message()). */
  bool AddRows(int i, int rows);
  bool Leaf();
  /** The choice decided exactly (the signs floating point leaves in
   * double-double, in rational arithmetic where that is too close);
   * `estimate` is its floating normal (either sign), `conditioning` the
   * unit rows' (Conditioning(5)). */
  bool ExactLeaf(const Vec6& estimate, double conditioning);
  /** Within a facet, whether the chosen faces of positive dimension lie
   * in a ridge found already, one of whose faces is not the facet's whole
   * face: their rows span that ridge, so the choice proves it again (its
   * faces there are the ridge's) or nothing (at the opposite normal such a
   * face would have to be the ridge's and its opposite's at once). */
  bool InKnownRidge() const;
  /** The chosen rows' normal, filtered (FilteredNormal), from n, their
   * floating normal (within a facet, the part orthogonal to the facet's
   * normal), and the unit rows' conditioning. */
  FilteredNormal ChoiceNormal(const Vec6& n, double conditioning);
  /** Its unit direction as the choice's normal: within a facet, the part
   * orthogonal to the facet's normal. */
  Vec6 Within(const Vec6& unit) const;
  bool DecideExactly(FilteredNormal& n, const Vec6& estimate);
  /** The facet at sign·n, exact, when the chosen faces are on it. */
  bool ExactFacet(FilteredNormal& n, int sign, const Vec6& estimate);
  /** A lower bound on the least singular value of the first `count` unit
   * rows (those of R_'s leading block; at most five). */
  double Conditioning(int count) const;
  /** Whether row q of summand i's choice is exactly dependent on the rows
   * before it (true, with message(), over the budget). */
  bool Dependent(int i, int q);
  /** G_i (x_v − x_t) for every vertex v of summand i, as positive integer
   * multiples (not reduced). */
  const std::vector<Difference>& Differences(int i, int t);
  void Accept(const FaceKey& face, const Vec6& normal);
  /** Calls visit(key) for each sum of one vertex of each of face's faces. */
  template <typename Visit>
  void ForEachMember(const FaceKey& face, const Visit& visit) const;
  /** Whether the normals of the facets through vertex sum `key` span R⁶
   * (decided exactly where floating point is not far from it). */
  bool NormalsSpan(const VertexKey& key);
  /** Facet f's exact normal (a multiple), from the rows of the choice that
   * proved it. */
  const Integer6& ExactNormal(int f);

  std::vector<Part> parts_;
  EnumerationLimits limits_;
  std::array<int, kMaxSummands> chosen_{};
  Eigen::Matrix<double, 6, 6> Q_;  // orthonormal basis of the chosen rows, in its first columns
  Eigen::Matrix<double, 6, 6> R_;  // the unit rows' triangular factor: row k = Q_ R_.col(k)
  std::vector<int> room_;          // room_[i]: the most rows summands i … L − 1 can add
  KnownNormals known_;             // the exact normals made by the decisions
  std::vector<EnumeratedFacet> facets_;
  InternTable<FaceKey, FaceKeyHash> facet_index_;
  std::vector<int> found_;
  std::size_t goal_ = 0;
  // What Ridges enumerates within: each summand's points, the facet's normal
  // as the fixed first row (fixed_ = 1; Q_'s first column; in rational
  // arithmetic the unit row axis_row_ stands for it), and where its ridges
  // go.
  std::array<Mask, kMaxSummands> within_{};
  int fixed_ = 0;
  Eigen::Index axis_ = 0;
  Integer6 axis_row_;
  DoubleDouble6 axis_approx_;
  std::vector<EnumeratedFacet>* ridges_ = nullptr;
  InternTable<FaceKey, FaceKeyHash> ridge_index_;
  long long leaves_ = 0, refined_leaves_ = 0, exact_leaves_ = 0, rank_checks_ = 0;
  std::string message_;
};

}  // namespace actpoly::internal::minkowski
