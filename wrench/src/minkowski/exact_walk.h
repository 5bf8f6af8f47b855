#pragma once

// The facets of a full-dimensional Σ_i G_i Q_i (Q_i ⊂ R³) by walking from
// facet to facet across their ridges, each crossing decided as the facet
// enumeration decides a choice of faces (exactly): the structured sum's
// route when the floating walk meets a tie its tolerances cannot settle.

#include <string>
#include <vector>

#include "face_key.h"
#include "facet_enumeration.h"
#include "hash_table.h"

namespace actpoly::internal::minkowski {

/**
 * From a first facet (the enumeration's first), every facet is reached
 * across ridges. A product facet's ridges replace one summand face S_j by a
 * facet T of it; a facet whose faces' dimensions add up to more than five
 * gets its ridges from FacetEnumeration::Ridges (the choices of four rows
 * inside its faces). Each ridge R comes with a choice T_i ⊆ R_i of faces
 * whose rows span it. The facet across R has faces S'_i ⊇ R_i, and the
 * faces of S'_k covering T_k (one dimension more) span S'_k's directions,
 * so for some k one of them has a direction off R's span, and is not in the
 * near facet's S_k. So the far facet is the one that some choice "T with
 * T_k replaced by a face of Q_k covering it, not in S_k" proves and that
 * contains R, other than the near facet: the crossing decides those
 * choices, in the order a rotation about R would reach them, until one
 * does. Each choice is decided by FacetEnumeration::Decide (a floating
 * normal from its own five rows, comparisons filtered by an error bound,
 * rational arithmetic for the rest), so no tolerance is carried from facet
 * to facet, and faces are exact keys.
 *
 * A ridge lies on two facets: every facet found counts itself on each of
 * its ridges at once, so a ridge is crossed only while one side is
 * unknown, and each crossing finds a new facet.
 */
class ExactWalk {
 public:
  explicit ExactWalk(FacetEnumeration& facets) : facets_(facets) {}

  /** Finds every facet into the enumeration's facets() (none found
   * before); false (with message()) over a budget, or where a ridge's far
   * facet is not found (which a correct decision of the choices rules
   * out). */
  bool Run();

  const std::string& message() const { return message_; }

 private:
  /** The next list of kept ridges, empty. */
  std::vector<EnumeratedFacet>& NextDegenerate();

  struct Candidate {
    double order;  // −cot θ, θ the angle of the rotation about the ridge that reaches the face
    int summand, option;
  };

  bool Fail(const std::string& why) {
    message_ = why;
    return false;
  }

  /** Counts the facets found since the last call on their ridges (a
   * degenerate facet's enumerated and kept); false over a budget. */
  bool Register();

  /** Calls visit(ridge, j) for each ridge of facet f: a product facet's
   * replace face j (its choice and normal not yet made: j ≥ 0), a
   * degenerate facet's are its kept ones (j = −1). False when visit is. */
  template <typename Visit>
  bool ForEachRidge(int f, const Visit& visit);

  /** Crosses `ridge` (faces R_i, outward normal r within the facet, and a
   * choice T_i ⊆ R_i spanning it) of facet f: the facet across it is found
   * (possibly new). */
  bool Cross(int f, const EnumeratedFacet& facet, const EnumeratedFacet& ridge);

  /** The choices T with one T_k replaced by a face covering it that is not
   * in the facet's S_k, in order of the angle of the rotation about the
   * ridge that reaches them from the facet's normal. */
  void Candidates(const EnumeratedFacet& facet, const EnumeratedFacet& ridge);

  /** A product facet's ridge replacing S_j by T: its choice (the ridge's
   * own faces) and outward normal, the part of S_j's direction towards T
   * orthogonal to the ridge's directions and the facet's normal (a floating
   * estimate: it only orders the candidates). */
  void CompleteProductRidge(const EnumeratedFacet& facet, EnumeratedFacet& ridge, int j) const;

  FacetEnumeration& facets_;
  InternTable<FaceKey, FaceKeyHash> ridges_;  // the ridges of the facets found
  std::vector<int> sides_;                    // how many of them are on each
  std::size_t registered_ = 0;
  std::vector<int> degenerate_of_;  // per facet: its kept ridges, or −1
  // The kept ridges: the first degenerate_count_ lists (the others are
  // memory kept for the next sum).
  std::vector<std::vector<EnumeratedFacet>> degenerate_ridges_;
  int degenerate_count_ = 0;
  InternTable<FaceKey, FaceKeyHash> shapes_;  // a degenerate facet's faces but its points…
  std::vector<int> shape_ridges_;             // … and its kept ridges, by shape
  std::vector<Candidate> candidates_;
  std::string message_;
};

/** The exact route's tables, kept from sum to sum (SumWorkspace owns one):
 * `choices` is Reset on each sum's summands, then walked. */
struct ExactWorkspace {
  FacetEnumeration choices;
  ExactWalk walk{choices};
};

}  // namespace actpoly::internal::minkowski
