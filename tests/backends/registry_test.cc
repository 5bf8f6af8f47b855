#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "actpoly/backends/backend.h"

namespace actpoly {
namespace {

TEST(RegistryTest, KnowsOurBackendsAndMakesEachByName) {
  const std::vector<std::string> known = KnownBackends();
  EXPECT_NE(std::find(known.begin(), known.end(), "dd"), known.end());
  EXPECT_NE(std::find(known.begin(), known.end(), "dd_exact"), known.end());
  for (const std::string& name : known) EXPECT_EQ(MakeBackend(name)->name(), name);
}

TEST(RegistryTest, UnknownNameListsTheKnownOnes) {
  try {
    (void)MakeBackend("lrs");
    FAIL() << "an unknown backend was made";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("\"lrs\""), std::string::npos) << message;
    EXPECT_NE(message.find("dd_exact"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace actpoly
