#include <CGAL/Epeck_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "actpoly/backends/internal/factories.h"
#include "cgal_backend.h"

namespace actpoly::internal {

std::unique_ptr<ConversionBackend> MakeCgalExactBackend() {
  using Backend = CgalBackend<CGAL::Exact_predicates_exact_constructions_kernel,
                              CGAL::Epeck_d<CGAL::Dynamic_dimension_tag>>;
  return std::make_unique<Backend>("cgal_exact", true);
}

}  // namespace actpoly::internal
