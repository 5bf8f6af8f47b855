# The conversion interface and what every backend shares (reduction to the
# full-dimensional case, canonical form, verification).
actpoly_add_module(actpoly_backend_interface backend_interface
  src/backend.cc
  src/canonical_form.cc
  src/conversion_steps.cc
  src/generator_form.cc
  src/lift.cc
  src/pointed_reduction.cc
  src/polarity.cc
  src/rational.cc
)
target_link_libraries(actpoly_backend_interface PUBLIC actpoly::geometry PkgConfig::GMPXX)

set(registry_definitions)
set(registry_backends)

# actpoly_add_backend(name SOURCES ... [PRIVATE libs...] [DEFINITION def]):
# the library actpoly::backend_<name> on the interface, linked into the
# registry, which lists it when compiled with DEFINITION.
macro(actpoly_add_backend name)
  cmake_parse_arguments(backend "" "DEFINITION" "SOURCES;PRIVATE" ${ARGN})
  add_library(actpoly_backend_${name} ${backend_SOURCES})
  add_library(actpoly::backend_${name} ALIAS actpoly_backend_${name})
  target_link_libraries(actpoly_backend_${name} PUBLIC actpoly::backend_interface PRIVATE ${backend_PRIVATE})
  actpoly_target_warnings(actpoly_backend_${name})
  actpoly_install(actpoly_backend_${name} backend_${name})
  list(APPEND registry_backends actpoly::backend_${name})
  if(backend_DEFINITION)
    list(APPEND registry_definitions ${backend_DEFINITION})
  endif()
endmacro()

# dd: our double-description method, floating point with an exact fallback.
actpoly_add_backend(dd SOURCES dd/dd_backend.cc)

if(ACTPOLY_WITH_CDD)
  # Only libcddgmp: it holds both the GMP (dd_*) and the floating (ddf_*)
  # variants; libcdd would bring a second, floating dd_*.
  find_path(CDD_INCLUDE_DIR cdd.h PATH_SUFFIXES cddlib REQUIRED)
  find_library(CDDGMP_LIBRARY cddgmp REQUIRED)
  actpoly_add_backend(cdd SOURCES cdd/cdd_backend.cc PRIVATE ${CDDGMP_LIBRARY} DEFINITION ACTPOLY_HAVE_CDD)
  target_include_directories(actpoly_backend_cdd SYSTEM PRIVATE ${CDD_INCLUDE_DIR})
  target_compile_definitions(actpoly_backend_cdd PRIVATE GMPRATIONAL)
endif()

if(ACTPOLY_WITH_QHULL)
  find_package(Qhull CONFIG REQUIRED)
  actpoly_add_backend(qhull SOURCES qhull/qhull_backend.cc PRIVATE Qhull::qhull_r DEFINITION ACTPOLY_HAVE_QHULL)
endif()

if(ACTPOLY_WITH_CGAL)
  # CGAL is header-only; each kernel in its own translation unit (they
  # compile slowly, and in parallel).
  find_package(CGAL 5.5 REQUIRED)
  actpoly_add_backend(cgal SOURCES cgal/cgal_inexact.cc cgal/cgal_exact.cc PRIVATE CGAL::CGAL
                      DEFINITION ACTPOLY_HAVE_CGAL)
  # With the sanitizers GCC 12 reports a "maybe uninitialized" inside CGAL's
  # Epic_converter (a default-constructed Plane_3 in a std::pair): a false
  # positive in third-party headers that -Werror must not stop on.
  target_compile_options(actpoly_backend_cgal PRIVATE -Wno-maybe-uninitialized)
endif()

# The registry: MakeBackend(name), KnownBackends().
add_library(actpoly_backends src/registry.cc)
add_library(actpoly::backends ALIAS actpoly_backends)
target_compile_definitions(actpoly_backends PRIVATE ${registry_definitions})
target_link_libraries(actpoly_backends PUBLIC actpoly::backend_interface PRIVATE ${registry_backends})
actpoly_target_warnings(actpoly_backends)
actpoly_install(actpoly_backends backends)
