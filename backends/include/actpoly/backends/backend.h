#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "actpoly/backends/conversion.h"

namespace actpoly {

namespace internal {
struct CanonicalForm;
}  // namespace internal

/** What a backend can do. An input outside these gets kUnsupported. */
struct BackendCapabilities {
  bool unbounded = true;   ///< handles rays and unbounded H-reps
  bool exact = false;      ///< exact rational arithmetic on exact inputs
  /** The core's H→V needs an interior point: the base class first moves
   * implicit equalities (found by LP) into the equalities. */
  bool needs_interior_point = false;
  int max_dimension = -1;  ///< largest ambient dimension handled, −1 for any
};

/**
 * A conversion between H- and V-representations (docs/design.md §2–§3).
 *
 * The public methods do what every backend shares: argument checks, trivial
 * cases (empty V-rep, a single point, equalities, lineality), the reduction of
 * a lower-dimensional set to its affine hull, redundancy removal, incidence
 * and the validity check. A backend implements only the full-dimensional core:
 * DoFacets and DoGenerators. Backends are re-entrant: const and free of
 * global state (or serialise it inside).
 */
class ConversionBackend {
 public:
  virtual ~ConversionBackend() = default;
  ConversionBackend(const ConversionBackend&) = delete;
  ConversionBackend& operator=(const ConversionBackend&) = delete;

  /** The registry name ("dd", "cdd_exact", …). */
  const std::string& name() const { return name_; }
  const BackendCapabilities& capabilities() const { return capabilities_; }

  /** conv(V) + cone(R) as inequalities (facets) and equalities (affine hull),
   * with the extreme points and rays and their incidence. */
  [[nodiscard]] Conversion ToHRepresentation(const VPolytope& P) const;

  /** { A x ≤ b, C x = d } as extreme points and rays (lines as ± pairs), with
   * its irredundant H-rep and their incidence. */
  [[nodiscard]] Conversion ToVRepresentation(const HPolytope& P) const;

 protected:
  ConversionBackend(std::string name, BackendCapabilities capabilities)
      : name_(std::move(name)), capabilities_(capabilities) {}

  /** What a backend core reports besides its result. Redundant rows or
   * generators are allowed; the base class removes them. */
  struct CoreOutcome {
    CoreOutcome();
    CoreOutcome(CoreOutcome&&) noexcept;
    CoreOutcome& operator=(CoreOutcome&&) noexcept;
    ~CoreOutcome();

    ConversionStatus status = ConversionStatus::kOk;  ///< kOk, kEmpty, kNumericalFailure or kUnsupported
    bool exact_fallback = false;
    std::string message;
    /** Optional: a core that knows the irredundant form and incidence of
     * its result (the DD does, from its zero sets) returns it here, indexed
     * into its own rows (DoFacets) or its input rows and own generators
     * (DoGenerators); the base class then skips its own canonicalisation. */
    std::unique_ptr<internal::CanonicalForm> form;
  };

  /** DoFacets' result: rows A z ≤ b. */
  struct CoreFacets : CoreOutcome {
    Eigen::MatrixXd A;  ///< m × k
    Eigen::VectorXd b;  ///< m
  };

  /** DoGenerators' result: conv(points) + cone(rays). */
  struct CoreGenerators : CoreOutcome {
    Eigen::MatrixXd points;  ///< k × n
    Eigen::MatrixXd rays;    ///< k × r
  };

  /** Facet-defining inequalities A z ≤ b of conv(points) + cone(rays) ⊂ Rᵏ,
   * where the points and rays affinely span Rᵏ (k ≥ 1, at least one point). */
  virtual CoreFacets DoFacets(const Eigen::MatrixXd& points, const Eigen::MatrixXd& rays) const = 0;

  /** Points and rays generating { z ∈ Rᵏ : A z ≤ b }, where A (m × k) has rank
   * k (so the set has no lines), or status kEmpty. */
  virtual CoreGenerators DoGenerators(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) const = 0;

  /** DoGenerators for a core that only hulls points: polarity about the
   * centre c of the largest inscribed ball. { aᵢᵀz ≤ bᵢ } is bounded with c
   * inside iff the dual points qᵢ = aᵢ/(bᵢ − aᵢᵀc) have the origin inside
   * their hull, and each dual facet nᵀq ≤ β (β > 0, from DoFacets) is the
   * vertex c + n/β. kEmpty when the ball has negative radius; kUnsupported
   * (with the reason) when there is no interior point or the set is
   * unbounded. */
  CoreGenerators GeneratorsByPolarity(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) const;

 private:
  void FillHRepresentation(const VPolytope& P, Conversion& out) const;
  void FillVRepresentation(const HPolytope& P, Conversion& out) const;

  std::string name_;
  BackendCapabilities capabilities_;
};

/** backend.ToHRepresentation(P): the backend is named at the call. */
[[nodiscard]] inline Conversion ToHRepresentation(const VPolytope& P, const ConversionBackend& backend) {
  return backend.ToHRepresentation(P);
}

/** backend.ToVRepresentation(P). */
[[nodiscard]] inline Conversion ToVRepresentation(const HPolytope& P, const ConversionBackend& backend) {
  return backend.ToVRepresentation(P);
}

/** A backend by registry name.
 * @throws std::invalid_argument for an unknown name, listing the known ones. */
std::unique_ptr<ConversionBackend> MakeBackend(std::string_view name);

/** The registry names of the backends this build has, e.g. {"cdd", "cdd_exact", "dd", "dd_exact"}. */
std::vector<std::string> KnownBackends();

}  // namespace actpoly
