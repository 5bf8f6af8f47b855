#pragma once

#include <Eigen/Core>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "actpoly/geometry/h_polytope.h"
#include "actpoly/geometry/v_polytope.h"

/** @file
 * Polytopes whose combinatorics are known by construction, shared by the
 * tests, the benchmarks and the demo.
 */

namespace actpoly::testing {

/** The leg-like force polytope of docs/design.md §1 for one 3-DOF leg with g = 0:
 * the parallelepiped { f : |J_iᵀ f| ≤ τ_max,i } of a fixed, well-conditioned
 * Jacobian (entries ~0.3 m) and torque limits (50, 100, 100) N·m, intersected
 * with the inner friction pyramid of `edges` faces, μ = 0.8, normal +z:
 * 6 + edges rows in R³. The pyramid's apex at the origin is a degenerate
 * vertex (edges + 0 rows meet there). */
HPolytope MakeLegCone(int edges, double scale = 1.0);

/** The 2ᵈ rows of the cross-polytope { x : ±x₁ ± … ± x_d ≤ 1 } in R^d, every
 * sign pattern once (not normalised; b = 1). Each vertex ±e_i lies on 2ᵈ⁻¹
 * of them: a maximally degenerate LP. */
Eigen::MatrixXd CrossPolytopeRows(int d);

/** All vertices of a bounded { A x ≤ b } in R³ by brute force: every triple of
 * rows, solved and kept when feasible, duplicates merged. An oracle that
 * shares no code with the backends. */
Eigen::MatrixXd BruteForceVertices3(const HPolytope& P, double tol);

/** n points on the unit sphere in Rᵈ, seeded (every point is a vertex). */
Eigen::MatrixXd SpherePoints(int dimension, int n, unsigned seed);

/** The 2ⁿ sums Σ ±g_j of the columns of `generators`: a zonotope's V-rep with
 * its non-extreme points. */
Eigen::MatrixXd ZonotopeSums(const Eigen::MatrixXd& generators);

/** The 6-D wrench sums Σ_i G_i v_i over all vertex combinations of `legs`
 * (3 or 4) leg force parallelepipeds of a quadruped (docs/design.md §1): feet near
 * (±0.35, ±0.2, −0.5) m, torque limits of order 100 N·m, Jacobian entries of
 * order 0.3 m, seeded; 8^legs points, the V-rep of the zonotope
 * Σ_i G_i P_i with its non-extreme points. `generators` receives the
 * zonotope's 3·legs generators (centred at 0). */
Eigen::MatrixXd WrenchSums(int legs, unsigned seed, Eigen::MatrixXd* generators);

/** The facet normals of the zonotope with these generators (columns, in
 * R⁶), by the formula: every 5-subset of rank 5 gives a normal through the
 * generalised cross product, parallel ones merged, and both signs kept
 * (Althoff et al. 2010). An oracle independent of every backend. */
Eigen::MatrixXd ZonotopeFacetNormals(const Eigen::MatrixXd& generators);

/** One conformance case: an input in one representation and the counts of
 * the irredundant result, known from the construction. */
struct ConformanceCase {
  std::string name;
  bool h_input = true;  ///< input in `h` (H→V) or in `v` (V→H)
  HPolytope h = HPolytope::MakeEmpty(1);
  VPolytope v = VPolytope::MakeEmpty(1);
  int vertices = 0;
  int rays = 0;
  int facets = 0;
  int dimension = 0;  ///< −1 for the empty set
};

/** GoogleTest prints a case by its name. */
void PrintTo(const ConformanceCase& c, std::ostream* os);

/** The cases of the conformance suite. */
std::vector<ConformanceCase> ConformanceCases();

/** Seeded random unit directions (normalised standard normal vectors), the
 * same sequence for the same seed: the support-function checks' draws. */
class RandomDirections {
 public:
  explicit RandomDirections(unsigned seed) : rng_(seed) {}
  Eigen::VectorXd Next(Eigen::Index dimension) {
    Eigen::VectorXd u(dimension);
    for (Eigen::Index i = 0; i < dimension; ++i) u(i) = normal_(rng_);
    return u.normalized();
  }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
};

}  // namespace actpoly::testing
