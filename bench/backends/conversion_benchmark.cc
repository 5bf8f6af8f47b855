// Conversion benchmarks, each registered once per backend with the backend's
// name as the last path element, so that every run carries its baselines
// (cdd, cdd_exact, qhull) beside dd. Counters: the output size, whether an
// exact fallback ran, and `correct`, which is 1 when the result matches the
// exact reference (cdd_exact, or the construction) and 0 otherwise.
//
//   build/bench/actpoly_bench --benchmark_format=json

#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "actpoly/backends/backend.h"
#include "cases.h"
#include "compare.h"

namespace actpoly {
namespace {

// The exact result for an input, computed once per input by cdd_exact (the
// reference of the issue), or dd_exact when this build has no cddlib.
const Conversion& Reference(const std::string& key, const auto& input) {
  static std::map<std::string, Conversion> cache;
  auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  const std::vector<std::string> known = KnownBackends();
  const bool have_cdd = std::find(known.begin(), known.end(), "cdd_exact") != known.end();
  const std::unique_ptr<ConversionBackend> exact = MakeBackend(have_cdd ? "cdd_exact" : "dd_exact");
  Conversion result;
  if constexpr (std::is_same_v<std::decay_t<decltype(input)>, HPolytope>) {
    result = ToVRepresentation(input, *exact);
  } else {
    result = ToHRepresentation(input, *exact);
  }
  return cache.emplace(key, std::move(result)).first->second;
}

bool SameResult(const Conversion& a, const Conversion& b) {
  if (!a.succeeded() || !b.succeeded()) return false;
  const double scale = std::max(1.0, a.v_rep->vertices().cwiseAbs().maxCoeff());
  return testing::SameColumnSet(a.v_rep->vertices(), b.v_rep->vertices(), 1e-7 * scale) &&
         a.h_rep->num_inequalities() == b.h_rep->num_inequalities() &&
         testing::SameFacets(*a.h_rep, *b.h_rep, 1e-7 * scale);
}

void SetCounters(benchmark::State& state, const Conversion& result, bool correct) {
  state.counters["vertices"] = result.succeeded() ? result.v_rep->num_vertices() : 0;
  state.counters["facets"] = result.succeeded() ? result.h_rep->num_inequalities() : 0;
  state.counters["correct"] = correct ? 1 : 0;
  state.counters["exact_fallback"] = result.diagnostics.exact_fallback ? 1 : 0;
}

void HToVLegCone(benchmark::State& state, const std::string& backend_name, int edges) {
  const std::unique_ptr<ConversionBackend> backend = MakeBackend(backend_name);
  const HPolytope leg = testing::MakeLegCone(edges);
  Conversion result;
  for (auto _ : state) {
    result = ToVRepresentation(leg, *backend);
    benchmark::DoNotOptimize(result);
  }
  SetCounters(state, result, SameResult(result, Reference("leg" + std::to_string(edges), leg)));
}

void VToHSphere6D(benchmark::State& state, const std::string& backend_name, int n) {
  const std::unique_ptr<ConversionBackend> backend = MakeBackend(backend_name);
  const VPolytope cloud(testing::SpherePoints(6, n, 42));
  Conversion result;
  for (auto _ : state) {
    result = ToHRepresentation(cloud, *backend);
    benchmark::DoNotOptimize(result);
  }
  // Every point on the sphere is a vertex; the facets come from the reference.
  const Conversion& reference = Reference("sphere" + std::to_string(n), cloud);
  SetCounters(state, result, result.succeeded() && result.v_rep->num_vertices() == n && SameResult(result, reference));
}

// The slow generic route to an actuation wrench polytope: V→H of all 8^legs
// vertex sums (a zonotope in R⁶). Correct means the facet normals are exactly
// those of the zonotope formula (tests/support/cases.h), counted and matched.
void VToHWrenchSums(benchmark::State& state, const std::string& backend_name, int legs) {
  const std::unique_ptr<ConversionBackend> backend = MakeBackend(backend_name);
  Eigen::MatrixXd generators;
  const VPolytope sums(testing::WrenchSums(legs, 7, &generators));
  Conversion result;
  for (auto _ : state) {
    result = ToHRepresentation(sums, *backend);
    benchmark::DoNotOptimize(result);
  }
  const Eigen::MatrixXd normals = testing::ZonotopeFacetNormals(generators);
  bool correct = result.succeeded() && result.h_rep->num_inequalities() == normals.cols();
  for (Eigen::Index i = 0; correct && i < result.h_rep->num_inequalities(); ++i) {
    correct = (normals.transpose() * result.h_rep->A().row(i).transpose()).maxCoeff() > 1.0 - 1e-9;
  }
  SetCounters(state, result, correct);
}

int RegisterAll() {
  for (const std::string& name : KnownBackends()) {
    const bool slow = name.ends_with("_exact");
    benchmark::RegisterBenchmark(("BM_HToV_LegCone/" + name).c_str(), HToVLegCone, name, 4);
    benchmark::RegisterBenchmark(("BM_HToV_LegCone8/" + name).c_str(), HToVLegCone, name, 8);
    for (const int n : {32, 64, 128}) {
      auto* b = benchmark::RegisterBenchmark(("BM_VToH_Sphere6D/" + std::to_string(n) + "/" + name).c_str(),
                                             VToHSphere6D, name, n);
      b->Unit(benchmark::kMillisecond);
      if (slow) b->Iterations(1);
    }
    // Exact backends on these rounded sums compute the exact hull of the
    // rounding, with tens of thousands of sliver facets (dd_exact: 46 912
    // facets in 107 s for 3 legs; cdd_exact: over 2 minutes), so only the
    // floating ones run here.
    if (slow) continue;
    for (const int legs : {3, 4}) {
      // CGAL's exact predicates fall back to GMP on these near-degenerate
      // sums: 38–47 s for the 512 sums of 3 legs, so the 4096 of 4 legs are
      // left out for it.
      if (legs == 4 && name == "cgal") continue;
      auto* b = benchmark::RegisterBenchmark(("BM_VToH_WrenchSums/" + std::to_string(legs) + "/" + name).c_str(),
                                             VToHWrenchSums, name, legs);
      b->Unit(benchmark::kMillisecond);
      if (legs == 4 || name == "cgal") b->Iterations(1);
    }
  }
  return 0;
}

const int registered = RegisterAll();

}  // namespace
}  // namespace actpoly

BENCHMARK_MAIN();
