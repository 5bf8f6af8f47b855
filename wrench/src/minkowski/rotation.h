#pragma once

// Rotating a supporting direction of a sum about a face until another
// vertex becomes tight: how the walk crosses a ridge and finds its first
// facet.

#include "face_key.h"
#include "summand_faces.h"

namespace actpoly::internal::minkowski {

/**
 * Rotates u towards r (r ⊥ u, r ⊥ face S of u) until a new vertex of some
 * summand becomes tight; zero if none does (every vertex is on S). The tie
 * of vertex j is at angle θ with cos θ a + sin θ b = 0, a = u·(w_j − x) < 0
 * and b = r·(w_j − x); θ ∈ (0, π) falls as b/(−a) grows, so the first tie
 * maximises b/(−a), and then u' ∝ b u − a r. Only the neighbours of S_i in
 * the edge graph can tie first: the face they join S_i in is connected.
 * With `reached`, also the face S plus the candidates tight at the new
 * direction, each summand's grown vertex set closed to the smallest face
 * containing it (Closure): the neighbour's face, unless a summand's face
 * there is larger still.
 */
Vec6 Rotate(const SummandSet& summands, const Vec6& u, const Vec6& r, const FaceKey& S, FaceKey* reached = nullptr);

/** Rotates a generic direction u (in R^dimension) about its support face
 * until that face spans a hyperplane: then u is a facet's normal, up to its
 * snap. False when a rotation finds no vertex to tie. */
bool LiftToFacet(SummandSet& summands, int dimension, Vec6& u);

}  // namespace actpoly::internal::minkowski
