#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "actpoly/geometry/h_polytope.h"
#include "actpoly/geometry/v_polytope.h"

namespace actpoly {

/** How a conversion between representations ended. */
enum class ConversionStatus {
  kOk,                  ///< a bounded, nonempty result (possibly lower-dimensional)
  kUnbounded,           ///< a nonempty result with rays (handled, not an error)
  kEmpty,               ///< the set is empty; both representations say so
  kVerificationFailed,  ///< a result was produced but failed the validity check
  kNumericalFailure,    ///< the backend gave up; no result
  kUnsupported,         ///< the backend cannot handle this input (see capabilities)
};

/** "ok", "unbounded", "empty", "verification failed", … */
std::string_view ToString(ConversionStatus status);

/** Writes ToString(status). */
std::ostream& operator<<(std::ostream& os, ConversionStatus status);

/**
 * Which generators of the V-rep lie on which inequality of the H-rep of the
 * same set: facet f contains vertex v when bᶠ − aᶠᵀv is zero up to tolerance,
 * and ray r when aᶠᵀr is. Equalities contain every generator and are not
 * listed. Index lists are sorted.
 */
struct Incidence {
  std::vector<std::vector<int>> facet_vertices;
  std::vector<std::vector<int>> facet_rays;
  int num_facets() const { return static_cast<int>(facet_vertices.size()); }
};

/** What happened inside a conversion. */
struct ConversionDiagnostics {
  std::string backend;          ///< the registry name of the backend that ran
  double seconds = 0.0;         ///< wall time of the whole conversion
  bool verified = false;        ///< the validity check of the result passed
  bool exact_fallback = false;  ///< an exact-arithmetic re-run produced the result
  std::string message;          ///< why a failure or fallback happened, if it did
};

/**
 * The result of converting a polyhedron: both representations of the same set
 * in irredundant form (no redundant or duplicate rows, no non-extreme points;
 * for a lower-dimensional set the affine hull as equalities C x = d), their
 * incidence, a status and diagnostics. `h_rep` and `v_rep` are set whenever
 * succeeded() and for kVerificationFailed.
 */
struct Conversion {
  ConversionStatus status = ConversionStatus::kNumericalFailure;
  std::optional<HPolytope> h_rep;
  std::optional<VPolytope> v_rep;
  Incidence incidence;
  ConversionDiagnostics diagnostics;

  /** Whether the status is kOk, kUnbounded or kEmpty. */
  bool succeeded() const {
    return status == ConversionStatus::kOk || status == ConversionStatus::kUnbounded ||
           status == ConversionStatus::kEmpty;
  }
  /** dim of the set (−1 when empty), from the affine hull. Requires h_rep. */
  int dimension() const;
};

}  // namespace actpoly
