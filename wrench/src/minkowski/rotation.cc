#include "rotation.h"

#include <array>

#include "actpoly/geometry/internal/select.h"
#include "linear_hull.h"

namespace actpoly::internal::minkowski {

Vec6 Rotate(const SummandSet& summands, const Vec6& u, const Vec6& r, const FaceKey& S, FaceKey* reached) {
  struct Candidate {
    double a, b;
    int summand, vertex;
  };
  std::array<Candidate, kMaxSummands * kMaxSummandVertices> seen;
  int count = 0;
  double best_a = 0.0, best_b = 0.0;  // best_a = 0: no candidate yet
  for (int i = 0; i < summands.size(); ++i) {
    const Points6& W = summands[i].points();
    const int on = std::countr_zero(S.masks[i]);
    const double top_u = W.col(on).dot(u), top_r = W.col(on).dot(r);
    for (Mask candidates = summands[i].Neighbours(S.masks[i]); candidates; candidates &= candidates - 1) {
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
      const bool tight = best_b * x.a - best_a * x.b >= -summands[x.summand].tol() * length;
      reached->masks[x.summand] |= static_cast<Mask>(tight) << x.vertex;
    }
    for (int i = 0; i < summands.size(); ++i) {
      if (reached->masks[i] != S.masks[i]) reached->masks[i] = summands[i].Closure(reached->masks[i]);
    }
  }
  return next / length;
}

bool LiftToFacet(SummandSet& summands, int dimension, Vec6& u) {
  for (int step = 0; step < dimension; ++step) {
    const FaceKey S = summands.Support(u);
    SpanCounter span(dimension, kRelativeRankTolerance);
    span.Add(u);
    summands.AddDirections(S, span);
    if (span.rank() == dimension) break;
    const int free = span.rank();
    span.CompleteBasis();
    const Vec6 r = BasisVector(span, free, dimension);
    Vec6 next = Rotate(summands, u, r, S);
    if (next.isZero()) next = Rotate(summands, u, -r, S);
    if (next.isZero()) return false;
    u = next;
  }
  return true;
}

}  // namespace actpoly::internal::minkowski
