// The backend demo: one leg's feasible contact forces — the force
// parallelepiped of a 3-DOF leg intersected with a 4-sided friction pyramid
// (docs/design.md §1) — converted from H- to V-representation by every registered
// backend, timed, and checked against an exact computation.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "actpoly/backends/backend.h"
#include "cases.h"
#include "compare.h"

namespace {

// Median wall time of one conversion over enough repetitions for ~50 ms.
double MedianMicroseconds(const actpoly::ConversionBackend& backend, const actpoly::HPolytope& P) {
  using Clock = std::chrono::steady_clock;
  std::vector<double> samples;
  const Clock::time_point begin = Clock::now();
  while (samples.size() < 5 || (Clock::now() - begin < std::chrono::milliseconds(50) && samples.size() < 20000)) {
    const Clock::time_point start = Clock::now();
    const actpoly::Conversion result = actpoly::ToVRepresentation(P, backend);
    samples.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    if (!result.succeeded()) break;
  }
  std::nth_element(samples.begin(), samples.begin() + samples.size() / 2, samples.end());
  return samples[samples.size() / 2];
}

}  // namespace

int main() {
  const actpoly::HPolytope leg = actpoly::testing::MakeLegCone(4);
  std::printf(
      "Leg force polytope: torque box of a 3-DOF leg (|tau| <= 50/100/100 N m) through J^-T,\n"
      "intersected with the inner 4-sided friction pyramid (mu = 0.8): %d inequalities in R^3.\n\n",
      leg.num_inequalities());

  // The reference: exact rational arithmetic, then an oracle that shares no
  // code with any backend (every triple of rows solved by brute force).
  const actpoly::Conversion reference = actpoly::ToVRepresentation(leg, *actpoly::MakeBackend("dd_exact"));
  const Eigen::MatrixXd brute_force = actpoly::testing::BruteForceVertices3(leg, 1e-7);
  const bool reference_ok =
      reference.succeeded() && actpoly::testing::SameColumnSet(reference.v_rep->vertices(), brute_force, 1e-7);
  std::printf("reference dd_exact: %d vertices, %d facets; brute-force vertex enumeration agrees: %s\n\n",
              reference.v_rep->num_vertices(), reference.h_rep->num_inequalities(), reference_ok ? "yes" : "NO");

  std::printf("%-10s %9s %7s %12s %9s %16s\n", "backend", "vertices", "facets", "median [us]", "verified",
              "agrees w/ exact");
  bool all_agree = reference_ok;
  for (const std::string& name : actpoly::KnownBackends()) {
    const std::unique_ptr<actpoly::ConversionBackend> backend = actpoly::MakeBackend(name);
    const actpoly::Conversion result = actpoly::ToVRepresentation(leg, *backend);
    const bool agrees = result.succeeded() &&
                        actpoly::testing::SameColumnSet(result.v_rep->vertices(), reference.v_rep->vertices(), 1e-7) &&
                        actpoly::testing::SameFacets(*result.h_rep, *reference.h_rep, 1e-9);
    all_agree &= agrees;
    std::printf("%-10s %9d %7d %12.2f %9s %16s\n", name.c_str(), result.succeeded() ? result.v_rep->num_vertices() : 0,
                result.succeeded() ? result.h_rep->num_inequalities() : 0, MedianMicroseconds(*backend, leg),
                result.diagnostics.verified ? "yes" : "no", agrees ? "yes" : "NO");
  }
  std::printf("\n%s\n", all_agree ? "All backends agree with the exact result." : "DISAGREEMENT: see the table.");
  return all_agree ? 0 : 1;
}
