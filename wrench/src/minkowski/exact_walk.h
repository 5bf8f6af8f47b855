#pragma once

// The facets of a full-dimensional Σ_i G_i Q_i (Q_i ⊂ R³) by walking from
// facet to facet across their ridges, each crossing decided as the facet
// enumeration decides a choice of faces (exactly): the structured sum's
// route when the floating walk meets a tie its tolerances cannot settle.

#include <string>
#include <unordered_set>
#include <vector>

#include "face_key.h"
#include "facet_enumeration.h"

namespace actpoly::internal::minkowski {

/**
 * From a first facet (the enumeration's first), every facet is reached
 * across ridges. A product facet's ridges replace one summand face S_j by a
 * facet T of it; the facet across ridge R (faces R_i, independent directions
 * spanning four dimensions) has faces S'_i ⊇ R_i, and among the faces of
 * some Q_k that cover R_k (one dimension more) one lies in S'_k with a
 * direction off R's span (the faces covering R_k in S'_k span S'_k's
 * directions). So the facet is the one that some choice "R with R_k
 * replaced by a face covering it" proves and that contains R, other than
 * the facet crossed from: the crossing decides those choices, in the order
 * a rotation about R would reach them, until one does. Each choice is
 * decided by FacetEnumeration::Decide (a floating normal from its own five
 * rows, comparisons filtered by an error bound, rational arithmetic for the
 * rest), so no tolerance is carried from facet to facet.
 *
 * A facet that is not a product (its summand faces' dimensions add up to
 * more than five) ends the walk (false, with message()): its ridges are
 * not listed here, and the caller enumerates every choice instead.
 */
class ExactWalk {
 public:
  explicit ExactWalk(FacetEnumeration& facets) : facets_(facets) {}

  /** Finds every facet into the enumeration's facets(); false (with
   * message()) at a facet that is not a product, or over a budget. */
  bool Run();

  const std::string& message() const { return message_; }

 private:
  struct Candidate {
    double order;  // −cot θ, θ the angle of the rotation about the ridge that reaches the face
    int summand, option;
  };

  bool Fail(const std::string& why) {
    message_ = why;
    return false;
  }

  /** Crosses `ridge` (faces R_i, outward normal r within the facet, and a
   * choice T_i ⊆ R_i spanning it) of facet f: the facet across it is found
   * (possibly new). */
  bool Cross(int f, const EnumeratedFacet& facet, const EnumeratedFacet& ridge);

  /** The choices T with one T_k replaced by a face covering it that is not
   * in the facet's S_k, in order of the angle of the rotation about the
   * ridge that reaches them from the facet's normal. */
  void Candidates(const EnumeratedFacet& facet, const EnumeratedFacet& ridge);

  /** A product facet's ridge replacing S_j by T: its outward normal, the
   * part of S_j's direction towards T orthogonal to the ridge's directions
   * and the facet's normal (a floating estimate: it only orders the
   * candidates). */
  Vec6 RidgeNormal(const EnumeratedFacet& facet, const EnumeratedFacet& ridge, int j) const;

  FacetEnumeration& facets_;
  std::unordered_set<FaceKey, FaceKeyHash> crossed_;
  std::vector<Candidate> candidates_;
  std::vector<EnumeratedFacet> ridges_;
  std::string message_;
};

}  // namespace actpoly::internal::minkowski
