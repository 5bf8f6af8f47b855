#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "actpoly/backends/internal/factories.h"
#include "cgal_backend.h"

namespace actpoly::internal {

std::unique_ptr<ConversionBackend> MakeCgalBackend() {
  using Backend = CgalBackend<CGAL::Exact_predicates_inexact_constructions_kernel,
                              CGAL::Epick_d<CGAL::Dynamic_dimension_tag>>;
  return std::make_unique<Backend>("cgal", false);
}

}  // namespace actpoly::internal
