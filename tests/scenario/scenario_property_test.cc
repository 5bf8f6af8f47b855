// The scenario reader against mutated example files (a fuzz campaign with a
// fixed seed in CI, RC_PARAMS): deleted, duplicated and inserted spans,
// random bytes, and numbers replaced by extreme ones. Every text either
// parses or is refused with std::invalid_argument naming its source: no
// other exception, no crash, no hang.

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "actpoly/scenario/scenario.h"

namespace actpoly {
namespace {

std::string Example(const std::string& name) {
  std::ifstream file(std::string(ACTPOLY_SCENARIOS_DIR) + "/" + name);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// One mutation of `text` at a position drawn from [0, size].
std::string Mutate(std::string text) {
  const std::size_t at = *rc::gen::inRange<std::size_t>(0, text.size() + 1);
  const std::size_t length = *rc::gen::inRange<std::size_t>(0, 40);
  switch (*rc::gen::inRange(0, 5)) {
    case 0:  // delete a span
      text.erase(at, length);
      break;
    case 1:  // duplicate a span
      text.insert(at, text.substr(at, length));
      break;
    case 2:  // insert random bytes, NUL and high bytes included
      text.insert(at, *rc::gen::container<std::string>(length, rc::gen::arbitrary<char>()));
      break;
    case 3: {  // a number made extreme
      static const std::vector<std::string> extremes = {"1e308",    "-1e308", "1e400", "4294967299",
                                                        "-0",       "1e-320", "NaN",   "99999999999999999999",
                                                        "[[[[]]]]", "null",   "\"\"",  "-2147483649"};
      text.insert(at, *rc::gen::elementOf(extremes));
      break;
    }
    default:  // brackets opened deep
      text.insert(at, std::string(*rc::gen::inRange<std::size_t>(1, 5000), '['));
      break;
  }
  return text;
}

RC_GTEST_PROP(ScenarioPropertyTest, MutatedExamplesParseOrAreRefusedNamingTheSource, ()) {
  static const std::vector<std::string> examples = {Example("hyq_stance.json"), Example("jacobians.json"),
                                                    Example("hyq_optimise.json")};
  std::string text = *rc::gen::elementOf(examples);
  const int mutations = *rc::gen::inRange(1, 4);
  for (int m = 0; m < mutations; ++m) text = Mutate(std::move(text));
  try {
    (void)ParseScenario(text, "mutated.json");
    RC_TAG("parsed");
  } catch (const std::invalid_argument& error) {
    RC_TAG("refused");
    RC_ASSERT(std::string(error.what()).rfind("mutated.json", 0) == 0);
  }
}

}  // namespace
}  // namespace actpoly
