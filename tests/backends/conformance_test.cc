// One conformance suite, run by every registered backend on the same cases;
// the expected counts come from the constructions in
// tests/support/cases.cc, never from a backend.

#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "actpoly/backends/backend.h"
#include "cases.h"
#include "checks.h"

namespace actpoly {
namespace {

using testing::ConformanceCase;

class ConformanceTest : public ::testing::TestWithParam<std::tuple<std::string, ConformanceCase>> {};

TEST_P(ConformanceTest, ConvertsToTheKnownIrredundantResult) {
  const auto& [backend_name, c] = GetParam();
  const std::unique_ptr<ConversionBackend> backend = MakeBackend(backend_name);
  const Conversion result = c.h_input ? ToVRepresentation(c.h, *backend) : ToHRepresentation(c.v, *backend);
  if (c.rays > 0 && !backend->capabilities().unbounded) {
    // A backend that cannot do unbounded sets must say so, not guess.
    EXPECT_EQ(result.status, ConversionStatus::kUnsupported);
    EXPECT_FALSE(result.diagnostics.message.empty());
    return;
  }
  ASSERT_TRUE(result.succeeded()) << ToString(result.status) << ": " << result.diagnostics.message;
  EXPECT_TRUE(result.diagnostics.verified);
  EXPECT_EQ(result.diagnostics.backend, backend_name);
  if (c.dimension < 0) {
    EXPECT_EQ(result.status, ConversionStatus::kEmpty);
    EXPECT_TRUE(result.v_rep->IsEmpty());
    EXPECT_TRUE(result.h_rep->IsEmpty());
    return;
  }
  EXPECT_EQ(result.status, c.rays > 0 ? ConversionStatus::kUnbounded : ConversionStatus::kOk);
  EXPECT_EQ(result.v_rep->num_vertices(), c.vertices);
  EXPECT_EQ(result.v_rep->num_rays(), c.rays);
  EXPECT_EQ(result.h_rep->num_inequalities(), c.facets);
  EXPECT_EQ(result.dimension(), c.dimension);
  EXPECT_TRUE(c.h_input ? testing::IsCorrectVRepresentation(c.h, result, 11)
                        : testing::IsCorrectHRepresentation(c.v, result, 11));
}

std::string CaseName(const ::testing::TestParamInfo<ConformanceTest::ParamType>& info) {
  std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param).name;
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllBackends, ConformanceTest,
                         ::testing::Combine(::testing::ValuesIn(KnownBackends()),
                                            ::testing::ValuesIn(testing::ConformanceCases())),
                         CaseName);

}  // namespace
}  // namespace actpoly
