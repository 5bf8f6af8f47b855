# The conversion interface and what every backend shares (reduction to the
# full-dimensional case, canonical form, verification).
actpoly_add_module(actpoly_backend_interface backend_interface
  src/backend.cc
  src/canonical_form.cc
  src/rational.cc
)
target_link_libraries(actpoly_backend_interface PUBLIC actpoly::geometry PkgConfig::GMPXX)

# dd: our double-description method, floating point with an exact fallback.
add_library(actpoly_backend_dd dd/dd_backend.cc)
add_library(actpoly::backend_dd ALIAS actpoly_backend_dd)
target_link_libraries(actpoly_backend_dd PUBLIC actpoly::backend_interface)
actpoly_target_warnings(actpoly_backend_dd)
actpoly_install(actpoly_backend_dd backend_dd)

set(registry_definitions)
set(registry_backends actpoly::backend_dd)

if(ACTPOLY_WITH_CDD)
  # Only libcddgmp: it holds both the GMP (dd_*) and the floating (ddf_*)
  # variants; libcdd would bring a second, floating dd_*.
  find_path(CDD_INCLUDE_DIR cdd.h PATH_SUFFIXES cddlib REQUIRED)
  find_library(CDDGMP_LIBRARY cddgmp REQUIRED)
  add_library(actpoly_backend_cdd cdd/cdd_backend.cc)
  add_library(actpoly::backend_cdd ALIAS actpoly_backend_cdd)
  target_include_directories(actpoly_backend_cdd SYSTEM PRIVATE ${CDD_INCLUDE_DIR})
  target_compile_definitions(actpoly_backend_cdd PRIVATE GMPRATIONAL)
  target_link_libraries(actpoly_backend_cdd PUBLIC actpoly::backend_interface PRIVATE ${CDDGMP_LIBRARY})
  actpoly_target_warnings(actpoly_backend_cdd)
  actpoly_install(actpoly_backend_cdd backend_cdd)
  list(APPEND registry_definitions ACTPOLY_HAVE_CDD)
  list(APPEND registry_backends actpoly::backend_cdd)
endif()

if(ACTPOLY_WITH_QHULL)
  find_package(Qhull CONFIG REQUIRED)
  add_library(actpoly_backend_qhull qhull/qhull_backend.cc)
  add_library(actpoly::backend_qhull ALIAS actpoly_backend_qhull)
  target_link_libraries(actpoly_backend_qhull PUBLIC actpoly::backend_interface PRIVATE Qhull::qhull_r)
  actpoly_target_warnings(actpoly_backend_qhull)
  actpoly_install(actpoly_backend_qhull backend_qhull)
  list(APPEND registry_definitions ACTPOLY_HAVE_QHULL)
  list(APPEND registry_backends actpoly::backend_qhull)
endif()

if(ACTPOLY_WITH_CGAL)
  # CGAL is header-only; each kernel in its own translation unit (they
  # compile slowly, and in parallel).
  find_package(CGAL 5.5 REQUIRED)
  add_library(actpoly_backend_cgal cgal/cgal_inexact.cc cgal/cgal_exact.cc)
  add_library(actpoly::backend_cgal ALIAS actpoly_backend_cgal)
  target_link_libraries(actpoly_backend_cgal PUBLIC actpoly::backend_interface PRIVATE CGAL::CGAL)
  actpoly_target_warnings(actpoly_backend_cgal)
  actpoly_install(actpoly_backend_cgal backend_cgal)
  list(APPEND registry_definitions ACTPOLY_HAVE_CGAL)
  list(APPEND registry_backends actpoly::backend_cgal)
endif()

# The registry: MakeBackend(name), KnownBackends().
add_library(actpoly_backends src/registry.cc)
add_library(actpoly::backends ALIAS actpoly_backends)
target_compile_definitions(actpoly_backends PRIVATE ${registry_definitions})
target_link_libraries(actpoly_backends PUBLIC actpoly::backend_interface PRIVATE ${registry_backends})
actpoly_target_warnings(actpoly_backends)
actpoly_install(actpoly_backends backends)
