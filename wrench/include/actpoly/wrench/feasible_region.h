#pragma once

#include <Eigen/Core>
#include <string>

#include "actpoly/backends/backend.h"
#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/feasibility.h"
#include "actpoly/wrench/stance.h"

namespace actpoly {

/** A convex polygon of CoM positions (x, y) (m, base frame) at one height. */
struct Region {
  enum class Status {
    kOk,         ///< a polygon, possibly a segment or a single point
    kEmpty,      ///< no CoM position at this height is feasible
    kUnbounded,  ///< the constraints do not bound the CoM (e.g. no force limit on sloped contacts)
    kFailed,     ///< a numerical failure (message says where)
  };
  Status status = Status::kFailed;
  Eigen::Matrix2Xd vertices;  ///< counter-clockwise, no repeated or collinear vertices
  double area = 0.0;          ///< m²
  std::string message;  ///< why, when not kOk; from a stance's preimage, why it cut the whole H-rep
};

/** What the CoM must satisfy (docs/design.md §1): mass m (kg), the CoM height z
 * (m) and gravity g⃗; the required wrench is static, w_req(x, y) =
 * [−m g⃗ ; ((x, y, z) − o) × (−m g⃗)]. */
struct RegionQuery {
  double mass = 0.0;
  double height = 0.0;
  Eigen::Vector3d gravity = kDefaultGravity;
};

/**
 * The set of (x, y) with w_req(x, y) ∈ `wrench_set` (an H-rep in R⁶ about
 * p_WO): since w_req is affine in (x, y), the exact preimage, a 2-D
 * half-plane intersection converted by `backend`. With the FWP this is the
 * feasible region, with the CWC the support region, with the AWP the
 * actuation region (Orsolino et al., T-RO 2020).
 * @throws std::invalid_argument for m ≤ 0 or non-finite query values.
 */
[[nodiscard]] Region RegionByPreimage(const HPolytope& wrench_set, const Eigen::Vector3d& p_WO,
                                      const RegionQuery& query, const ConversionBackend& backend);

/**
 * The same preimage from the stance, cutting only the facets it needs: for
 * the feasible and actuation regions, the facets of the FWP or AWP that the
 * plane of w_req(x, y) crosses, walked around that plane's section from the
 * facet at one support point of the region (one lifted LP), the rest of the
 * sum never computed; for the support region, the CWC's H-rep by `backend`.
 * When the section cannot be walked so (fewer than three contacts, a region
 * that is a segment or a point, a check of the walk failing), the whole FWP
 * or AWP by the structured sum and its preimage; `message` then says why.
 * @throws std::invalid_argument for m ≤ 0 or non-finite query values.
 */
[[nodiscard]] Region RegionByPreimage(const Stance& stance, ContactLimits limits, const RegionQuery& query,
                                      const ConversionBackend& backend);

/**
 * The same region without any H-rep of a sum: Bretl and Lall's iterative
 * projection of { (f, x, y) : A_i f_i ≤ b_i, Σ G_i f_i = w_req(x, y) } onto
 * (x, y), each support point by the lifted LP, refined edge by edge until
 * every edge of the inner polygon is supporting (no area criterion: the
 * result is the exact polygon, up to the LP's tolerance `tol` in m).
 * `limits` picks the feasible (both), support (friction) or actuation region.
 */
[[nodiscard]] Region RegionByProjection(const Stance& stance, ContactLimits limits, const RegionQuery& query,
                                        double tol = kRelativeQueryTolerance);

}  // namespace actpoly
