#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "actpoly/backends/backend.h"

namespace actpoly {

/** How a leg's actuation polytope is computed (docs/design.md §1). */
enum class ActuationMethod {
  /** Seed Eq. 5: f_k = J⁻ᵀ(g − τ_k) over the 2ⁿ torque-box vertices τ_k;
   * n = 3 and J invertible only. */
  kVertexMapping,
  /** Seed Eq. 4: f_k = (Jᵀ)⁺(g − τ_k) for n ≥ 3, J of rank 3. A superset of
   * the true polytope when n > 3: it keeps torques outside Im Jᵀ. */
  kPseudoInverse,
  /** Chiacchio et al. (1997): the exact vertices for n ≥ 3, J of rank 3, as
   * the feasible solutions of the C(2n, 3) systems of three active torque
   * limits. */
  kChiacchio,
  /** The exact H-rep τ_min ≤ g − Jᵀf ≤ τ_max, converted by the backend; any
   * n and rank (an unbounded polyhedron with rays when rank J < 3). */
  kHRep,
};

/** "vertex_mapping", "pseudo_inverse", "chiacchio", "hrep". */
std::string_view ToString(ActuationMethod method);

/** @throws std::invalid_argument for an unknown name, listing the known ones. */
ActuationMethod ParseActuationMethod(std::string_view name);

enum class ActuationStatus {
  kOk,
  kNotApplicable,   ///< the vertex method does not apply (n < 3, rank J < 3, n ≠ 3 for vertex mapping)
  kIllConditioned,  ///< a vertex method on a Jacobian with condition number above kMaxConditionNumber
};

/** The force polytope of one leg, P = { f : τ_min ≤ g − Jᵀ f ≤ τ_max } (N, in
 * the frame of J), with both representations and their incidence. */
struct ActuationPolytope {
  ActuationStatus status = ActuationStatus::kNotApplicable;
  ActuationMethod method = ActuationMethod::kHRep;
  /** σ_max/σ_min of J (∞ when rank J < 3): how far from a singularity. */
  double condition_number = 0.0;
  std::string message;  ///< why the method did not apply
  Conversion polytope;  ///< set when status is kOk
};

/** Vertex methods refuse a Jacobian whose condition number exceeds this: the
 * vertices J⁻ᵀ(g − τ_k) lose about log10(κ) of the 16 digits. */
inline constexpr double kMaxConditionNumber = 1e8;

/** The largest torque (and gravity torque) a leg may have, in N·m: beyond
 * any actuator, and far enough from overflow that J⁻ᵀτ and the conversions'
 * products of it stay finite. */
inline constexpr double kMaxTorque = 1e12;

/**
 * The actuation (force) polytope of a leg with foot Jacobian J (3×n), gravity
 * torques g (n; pass zeros to ignore the leg's weight, as the Python
 * reference does) and torque limits τ_min ≤ τ_max (n), by `method`.
 *
 * @throws std::invalid_argument naming the argument for wrong sizes,
 * non-finite entries, τ_min > τ_max or a torque beyond ±kMaxTorque.
 */
[[nodiscard]] ActuationPolytope ComputeActuationPolytope(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                                         const Eigen::Ref<const Eigen::VectorXd>& g,
                                                         const Eigen::Ref<const Eigen::VectorXd>& tau_min,
                                                         const Eigen::Ref<const Eigen::VectorXd>& tau_max,
                                                         ActuationMethod method, const ConversionBackend& backend);

/** The points a vertex method gives, without converting them (3 × 2ⁿ for
 * kVertexMapping and kPseudoInverse, the distinct feasible vertices for
 * kChiacchio): the fast path for one leg. Empty, with `why` set, when the
 * method does not apply (see ComputeActuationPolytope).
 * @throws std::invalid_argument as ComputeActuationPolytope, and for kHRep. */
Eigen::Matrix3Xd ActuationVertices(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& g,
                                   const Eigen::Ref<const Eigen::VectorXd>& tau_min,
                                   const Eigen::Ref<const Eigen::VectorXd>& tau_max, ActuationMethod method,
                                   ActuationStatus* status = nullptr, std::string* why = nullptr,
                                   double* condition_number = nullptr);

/** The exact H-rep of P: rows [−Jᵀ; Jᵀ] f ≤ [τ_max − g; g − τ_min], with the
 * rows of joints that do not move the foot (a zero column of J) dropped when
 * they hold and the result empty when one does not. */
[[nodiscard]] HPolytope ActuationHRepresentation(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                                 const Eigen::Ref<const Eigen::VectorXd>& g,
                                                 const Eigen::Ref<const Eigen::VectorXd>& tau_min,
                                                 const Eigen::Ref<const Eigen::VectorXd>& tau_max);

}  // namespace actpoly
