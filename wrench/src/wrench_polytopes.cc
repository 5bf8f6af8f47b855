#include "actpoly/wrench/wrench_polytopes.h"

#include <Eigen/QR>
#include <algorithm>
#include <string>

#include "actpoly/geometry/tolerances.h"
#include "actpoly/wrench/internal/stance_summands.h"

namespace actpoly {
namespace {

using ContactSet = Conversion ContactSets::*;

Conversion Refusal(ConversionStatus status, std::string method, std::string message) {
  Conversion out;
  out.status = status;
  out.diagnostics.backend = std::move(method);
  out.diagnostics.message = std::move(message);
  if (status == ConversionStatus::kEmpty) {
    out.h_rep = HPolytope::MakeEmpty(6);
    out.v_rep = VPolytope::MakeEmpty(6);
  }
  return out;
}

/** The check every sum shares: each contact's set must be known, nonempty
 * (else the sum is empty) and, for the structured sum, bounded. */
std::optional<Conversion> CheckSummands(const Stance& stance, ContactSet set, SumMethod method, const char* what) {
  std::string empty, failed, unbounded;
  for (const ContactSets& c : stance.contacts()) {
    const Conversion& s = c.*set;
    if (s.status == ConversionStatus::kEmpty) {
      empty += (empty.empty() ? "" : ", ") + c.name;
    } else if (!s.succeeded()) {
      failed += (failed.empty() ? "" : ", ") + c.name + " (" + s.diagnostics.message + ")";
    } else if (s.status == ConversionStatus::kUnbounded) {
      unbounded += (unbounded.empty() ? "" : ", ") + c.name;
    }
  }
  const std::string name(ToString(method));
  if (!failed.empty()) {
    return Refusal(ConversionStatus::kNumericalFailure, name, std::string(what) + " of contacts failed: " + failed);
  }
  if (!empty.empty()) {
    return Refusal(ConversionStatus::kEmpty, name,
                   std::string(what) + " empty at " + empty + ": the leg cannot push within its limits");
  }
  if (!unbounded.empty() && method != SumMethod::kGeneric) {
    return Refusal(ConversionStatus::kUnsupported, name,
                   std::string(what) + " unbounded at " + unbounded + ": use the generic sum");
  }
  return std::nullopt;
}

Conversion GenericSum(const Stance& stance, ContactSet set, const ConversionBackend& backend) {
  std::vector<Eigen::Matrix<double, 6, 3>> G;
  std::vector<VPolytope> summands;
  for (int i = 0; i < stance.num_contacts(); ++i) {
    G.push_back(stance.G(i));
    summands.push_back(*(stance.contacts()[i].*set).v_rep);
  }
  return internal::GenericMinkowskiSum(G, summands, backend);
}

Conversion Sum(const Stance& stance, ContactSet set, SumMethod method, const ConversionBackend& backend,
               bool with_vertices, SumWorkspace* workspace) {
  if (method == SumMethod::kGeneric) return GenericSum(stance, set, backend);
  const std::vector<internal::Summand> summands = internal::StanceSummands(stance, set);
  Conversion result = internal::StructuredMinkowskiSum(summands, with_vertices, workspace);
  if (result.status != ConversionStatus::kNumericalFailure || method == SumMethod::kStructuredStrict) return result;
  // A near-degenerate tie the walk's tolerances cannot settle: the exact
  // walk decides every tie exactly; failing that (a sum not of full
  // dimension, or over its budget), the generic hull (verified, exact
  // fallback when needed) when it is small enough to take a second or so.
  std::string why = result.diagnostics.message;
  Conversion enumerated = internal::ExactMinkowskiSum(summands, with_vertices, workspace);
  if (enumerated.status == ConversionStatus::kOk) {
    enumerated.diagnostics.message = "structured walk failed (" + why + "); " + enumerated.diagnostics.message;
    return enumerated;
  }
  why += "; " + enumerated.diagnostics.message;
  double sums = 1.0;
  for (const ContactSets& c : stance.contacts()) sums *= static_cast<double>((c.*set).v_rep->num_vertices());
  if (sums > kMaxFallbackVertexSums) {
    result.diagnostics.message = "structured walk failed (" + why + "); the generic hull of " +
                                 std::to_string(static_cast<long long>(sums)) + " vertex sums is over the fallback's " +
                                 std::to_string(kMaxFallbackVertexSums) + " (SumMethod::kGeneric runs it)";
    return result;
  }
  result = GenericSum(stance, set, backend);
  result.diagnostics.message = "structured walk failed (" + why + "); generic hull by " + backend.name() +
                               (result.diagnostics.message.empty() ? "" : ": " + result.diagnostics.message);
  return result;
}

/** P = c + Σ_j [−1, 1] g_j when P has 8 vertices, each neighbour of vertex 0
 * (sharing two facets with it) gives a g_j, and every vertex is a corner. */
bool AddParallelepiped(const Conversion& P, const Eigen::Matrix<double, 6, 3>& G, Eigen::MatrixXd& generators,
                       Eigen::VectorXd& center) {
  if (!P.v_rep || P.v_rep->num_vertices() != 8 || P.incidence.num_facets() != 6) return false;
  const Eigen::MatrixXd& V = P.v_rep->vertices();
  std::vector<std::vector<int>> facets_of(8);
  for (int f = 0; f < 6; ++f) {
    for (int v : P.incidence.facet_vertices[f]) facets_of[v].push_back(f);
  }
  Eigen::Matrix3d g;
  int found = 0;
  for (int v = 1; v < 8 && found <= 3; ++v) {
    int shared = 0;
    for (int f : facets_of[v]) shared += std::count(facets_of[0].begin(), facets_of[0].end(), f);
    if (shared == 2 && found < 3) g.col(found) = 0.5 * (V.col(v) - V.col(0));
    if (shared == 2) ++found;
  }
  if (found != 3) return false;
  const Eigen::Vector3d c = V.col(0) + g.rowwise().sum();
  const double tol = kRelativeIncidenceTolerance * V.cwiseAbs().maxCoeff();
  for (int v = 0; v < 8; ++v) {
    const Eigen::Vector3d s = g.colPivHouseholderQr().solve(V.col(v) - c);
    if ((s.cwiseAbs() - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff() > kRelativeIncidenceTolerance ||
        (g * s + c - V.col(v)).norm() > tol) {
      return false;
    }
  }
  generators.conservativeResize(6, generators.cols() + 3);
  generators.rightCols(3) = G * g;
  center += G * c;
  return true;
}

}  // namespace

namespace internal {

std::vector<Summand> StanceSummands(const Stance& stance, Conversion ContactSets::*set) {
  std::vector<Summand> summands;
  for (int i = 0; i < stance.num_contacts(); ++i) {
    const Conversion& s = stance.contacts()[i].*set;
    const bool inequalities = s.h_rep && s.h_rep->num_equalities() == 0;
    summands.push_back({stance.G(i), s.v_rep->vertices(), s.incidence.facet_vertices,
                        inequalities ? s.h_rep->A() : Eigen::MatrixXd(0, 3),
                        inequalities ? s.h_rep->b() : Eigen::VectorXd(0)});
  }
  return summands;
}

}  // namespace internal

std::string_view ToString(SumMethod method) {
  switch (method) {
    case SumMethod::kStructured:
      return "structured";
    case SumMethod::kStructuredStrict:
      return "structured_strict";
    case SumMethod::kZonotope:
      return "zonotope";
    case SumMethod::kGeneric:
      return "generic";
  }
  return "?";
}

Conversion ComputeAWP(const Stance& stance, SumMethod method, const ConversionBackend& backend, bool with_vertices,
                      SumWorkspace* workspace) {
  if (auto refused = CheckSummands(stance, &ContactSets::actuation, method, "the actuation polytope")) {
    return *refused;
  }
  if (method != SumMethod::kZonotope)
    return Sum(stance, &ContactSets::actuation, method, backend, with_vertices, workspace);
  Eigen::MatrixXd generators(6, 0);
  Eigen::VectorXd center = Eigen::VectorXd::Zero(6);
  for (int i = 0; i < stance.num_contacts(); ++i) {
    if (!AddParallelepiped(stance.contacts()[i].actuation, stance.G(i), generators, center)) {
      return Refusal(ConversionStatus::kUnsupported, "zonotope",
                     "the actuation polytope of " + stance.contacts()[i].name +
                         " is not a parallelepiped (n = 3 and J invertible): use the structured sum");
    }
  }
  return internal::ZonotopeHRepresentation(generators, center);
}

Conversion ComputeFWP(const Stance& stance, SumMethod method, const ConversionBackend& backend, bool with_vertices,
                      SumWorkspace* workspace) {
  if (method == SumMethod::kZonotope) {
    return Refusal(ConversionStatus::kUnsupported, "zonotope", "the FWP is not a zonotope: use the structured sum");
  }
  if (auto refused = CheckSummands(stance, &ContactSets::feasible, method, "the feasible force set")) {
    return *refused;
  }
  return Sum(stance, &ContactSets::feasible, method, backend, with_vertices, workspace);
}

Conversion ComputeCWC(const Stance& stance, const ConversionBackend& backend) {
  Eigen::MatrixXd rays(6, 0);
  for (int i = 0; i < stance.num_contacts(); ++i) {
    const Eigen::MatrixXd mapped = stance.G(i) * stance.contacts()[i].cone_edges;
    rays.conservativeResize(6, rays.cols() + mapped.cols());
    rays.rightCols(mapped.cols()) = mapped;
  }
  Conversion out = backend.ToHRepresentation(VPolytope(Eigen::MatrixXd::Zero(6, 1), std::move(rays)));
  out.diagnostics.backend = "cwc_" + backend.name();
  return out;
}

}  // namespace actpoly
