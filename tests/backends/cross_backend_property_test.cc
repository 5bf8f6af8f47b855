// Cross-backend agreement: on random inputs in d = 2…7,
// every backend of the build returns the same set as dd: the same status
// and dimension, the same vertices (as a set) and the same facets (unit
// rows as a set), so every pair agrees. Floating cddlib is the exception
// the project exists for: its disagreements are counted (tagged), not
// failed. RC_PARAMS="seed=…" fixes the seed (scripts/test sets it); a failing
// case is shrunk and kept below as a named regression test.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <string>

#include "actpoly/backends/backend.h"
#include "compare.h"
#include "random_inputs.h"

namespace actpoly {
namespace {

using testing::GaussianPoints;
using testing::MaxPoints;
using testing::MaySkip;

// Each result against dd's; floating cdd only counted.
template <typename Input, typename Convert>
void RequireAgreementWithDd(const Input& input, Convert convert) {
  const Conversion reference = convert(input, *MakeBackend("dd"));
  RC_ASSERT(reference.succeeded());
  const double scale = std::max(1.0, reference.v_rep->vertices().cwiseAbs().maxCoeff());
  for (const std::string& name : KnownBackends()) {
    if (name == "dd") continue;
    const Conversion result = convert(input, *MakeBackend(name));
    if (MaySkip(name, result)) continue;
    RC_LOG() << name << ": " << ToString(result.status) << " " << result.diagnostics.message << "\n";
    const bool same = result.status == reference.status && result.dimension() == reference.dimension() &&
                      result.v_rep->num_vertices() == reference.v_rep->num_vertices() &&
                      result.h_rep->num_inequalities() == reference.h_rep->num_inequalities() &&
                      testing::SameColumnSet(result.v_rep->vertices(), reference.v_rep->vertices(), 1e-7 * scale) &&
                      testing::SameFacets(*result.h_rep, *reference.h_rep, 1e-7 * scale);
    if (name == "cdd") {
      if (!same) RC_TAG("floating cdd disagreed with dd");
      continue;
    }
    RC_LOG() << name << " vs dd: " << result.v_rep->num_vertices() << " vs " << reference.v_rep->num_vertices()
             << " vertices, " << result.h_rep->num_inequalities() << " vs " << reference.h_rep->num_inequalities()
             << " facets\n";
    RC_ASSERT(same);
  }
}

Conversion ToH(const VPolytope& P, const ConversionBackend& backend) { return ToHRepresentation(P, backend); }
Conversion ToV(const HPolytope& P, const ConversionBackend& backend) { return ToVRepresentation(P, backend); }

RC_GTEST_PROP(CrossBackendTest, EveryBackendHullsRandomPointsAlike, ()) {
  const int d = *rc::gen::inRange(2, 8);
  const int n = *rc::gen::inRange(d + 1, MaxPoints(d) + 1);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  RequireAgreementWithDd(VPolytope(GaussianPoints(d, n, seed)), ToH);
}

// Random unit normals with right-hand side 1, inside the box |x_i| ≤ 3 so
// that every backend (qhull and CGAL take bounded sets only) applies.
RC_GTEST_PROP(CrossBackendTest, EveryBackendIntersectsRandomHalfspacesAlike, ()) {
  const int d = *rc::gen::inRange(2, 8);
  const int m = *rc::gen::inRange(d + 1, (d <= 4 ? 16 : 8) + 1);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  Eigen::MatrixXd A(m + 2 * d, d);
  A << GaussianPoints(d, m, seed).transpose(), Eigen::MatrixXd::Identity(d, d), -Eigen::MatrixXd::Identity(d, d);
  Eigen::VectorXd b(m + 2 * d);
  b << Eigen::VectorXd::Ones(m), Eigen::VectorXd::Constant(2 * d, 3.0);
  RequireAgreementWithDd(HPolytope(A, b), ToV);
}

}  // namespace
}  // namespace actpoly
