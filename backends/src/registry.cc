#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "actpoly/backends/backend.h"
#include "actpoly/backends/internal/factories.h"

namespace actpoly {
namespace {

struct RegistryEntry {
  std::string name;
  std::function<std::unique_ptr<ConversionBackend>()> make;
};

// Which backends exist is decided by the build (ACTPOLY_WITH_*), here only.
const std::vector<RegistryEntry>& Registry() {
  static const std::vector<RegistryEntry> entries = {
#ifdef ACTPOLY_HAVE_CDD
      {"cdd", [] { return internal::MakeCddBackend(false); }},
      {"cdd_exact", [] { return internal::MakeCddBackend(true); }},
#endif
#ifdef ACTPOLY_HAVE_CGAL
      {"cgal", [] { return internal::MakeCgalBackend(); }},
      {"cgal_exact", [] { return internal::MakeCgalExactBackend(); }},
#endif
      {"dd", [] { return internal::MakeDdBackend({}); }},
      {"dd_exact", [] { return internal::MakeDdBackend({.exact_only = true}); }},
#ifdef ACTPOLY_HAVE_QHULL
      {"qhull", [] { return internal::MakeQhullBackend(); }},
#endif
  };
  return entries;
}

}  // namespace

std::unique_ptr<ConversionBackend> MakeBackend(std::string_view name) {
  for (const RegistryEntry& entry : Registry()) {
    if (entry.name == name) return entry.make();
  }
  std::string known;
  for (const RegistryEntry& entry : Registry()) known += (known.empty() ? "" : ", ") + entry.name;
  throw std::invalid_argument("unknown backend \"" + std::string(name) + "\"; known backends: " + known);
}

std::vector<std::string> KnownBackends() {
  std::vector<std::string> names;
  for (const RegistryEntry& entry : Registry()) names.push_back(entry.name);
  return names;
}

}  // namespace actpoly
