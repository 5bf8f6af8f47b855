#pragma once

#include <Eigen/Core>
#include <limits>
#include <string_view>

#include "actpoly/geometry/h_polytope.h"

namespace actpoly {

/** Which pyramid stands in for the circular friction cone (docs/design.md §1). */
enum class ConeApproximation {
  /** Edges on the cone, faces inside it: μ' = μ cos(π/k). Conservative; the
   * default (pymanoid's convention). */
  kInner,
  /** Faces tangent to the cone, edges outside: μ' = μ. For k = 4 and a
   * vertical normal |f_x| ≤ μ f_z, |f_y| ≤ μ f_z (jet-leg's convention). */
  kOuter,
};

/** "inner", "outer". */
std::string_view ToString(ConeApproximation approximation);
/** @throws std::invalid_argument for any other name. */
ConeApproximation ParseConeApproximation(std::string_view name);

/**
 * The linearised friction cone of one contact: the contact forces f (N, the
 * force the ground exerts on the foot) with
 *   u_j · f ≤ μ' (n · f),  u_j = cos θ_j t₁ + sin θ_j t₂,  θ_j = 2πj/k,
 * and f_min ≤ n · f ≤ f_max. Tangent basis: t₁ along e_x − (e_x·n)n (e_y
 * when n ∥ e_x), t₂ = n × t₁.
 */
struct FrictionCone {
  /** The most faces a pyramid may have: F = P ∩ C then has at most about
   * 2k + 8 vertices, which keeps every sum over the stance's legs within the
   * structured walk's vertex limit and its time in milliseconds. */
  static constexpr int kMaxEdges = 16;
  /** The largest μ taken (10⁶ already stands for a contact that does not
   * slip): beyond it the pyramid's rows, u_j − μ'n normalised, lose their
   * tangential part to rounding. */
  static constexpr double kMaxMu = 1e6;

  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< n, the contact normal (normalised on use)
  double mu = 0.8;                                    ///< 0 < μ ≤ kMaxMu
  int edges = 4;                                      ///< 3 ≤ k ≤ kMaxEdges
  ConeApproximation approximation = ConeApproximation::kInner;
  double f_min = 0.0;                                      ///< N, lower bound on n·f (≥ 0)
  double f_max = std::numeric_limits<double>::infinity();  ///< N, upper bound on n·f (∞: none)

  /** @throws std::invalid_argument naming the field: μ ≤ 0, above kMaxMu or
   * non-finite, a zero or non-finite normal, k outside [3, kMaxEdges],
   * f_min < 0, f_max < f_min. */
  void Validate() const;

  /** The unit normal n and the tangent basis (t₁, t₂) as the columns n, t₁, t₂. */
  Eigen::Matrix3d Frame() const;

  /** μ' of the faces: μ cos(π/k) (inner) or μ (outer). */
  double face_mu() const;

  /** The H-rep: k face rows, and the rows of f_min (when > 0) and f_max (when finite).
   * Without the bounds this is a cone with apex 0 (f_min = 0 is implied by the faces). */
  HPolytope ToHPolytope() const;

  /** The k edge rays (3 × k columns, unit): n + μ''(cos φ_j t₁ + sin φ_j t₂)
   * with φ_j = 2π(j + ½)/k and μ'' = μ'/cos(π/k). */
  Eigen::Matrix3Xd EdgeRays() const;

  bool operator==(const FrictionCone&) const = default;  ///< every field equal
};

}  // namespace actpoly
