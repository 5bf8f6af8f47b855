cmake_minimum_required(VERSION 3.25)
project(actpoly VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also go into the Python extension (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ACTPOLY_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(ACTPOLY_SANITIZE_THREAD "Build with -fsanitize=thread: the tests that use threads, labelled threads" OFF)
option(ACTPOLY_BUILD_TESTS "Build the test suite" ON)
option(ACTPOLY_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(ACTPOLY_BUILD_PYTHON "Build the Python bindings (pybind11, for /usr/bin/python3)" ON)
option(ACTPOLY_WITH_CDD "Build the cddlib backends (cdd, cdd_exact)" ON)
option(ACTPOLY_WITH_QHULL "Build the qhull backend" ON)
option(ACTPOLY_WITH_CGAL "Build the CGAL backends (cgal, cgal_exact)" ON)

if(ACTPOLY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ACTPOLY_SANITIZE_THREAD)
  if(ACTPOLY_SANITIZE)
    message(FATAL_ERROR "ACTPOLY_SANITIZE and ACTPOLY_SANITIZE_THREAD exclude each other (one runtime per process)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
find_package(NLopt REQUIRED)  # the URDF legs' IK and the stance optimiser
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)

# Warnings as errors on our own targets only (dependencies are included as
# SYSTEM headers by their imported targets).
function(actpoly_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()

include(GNUInstallDirs)

# actpoly_install(target alias): the library goes into the installed,
# exported package as actpoly::alias (find_package(actpoly)).
function(actpoly_install target alias)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${alias})
  install(TARGETS ${target} EXPORT actpolyTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# actpoly_add_module(target alias sources...): one of our libraries, with its
# public headers under include/ (installed), our warnings, and installed.
function(actpoly_add_module target alias)
  add_library(${target} ${ARGN})
  add_library(actpoly::${alias} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  actpoly_target_warnings(${target})
  actpoly_install(${target} ${alias})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# The DD's zero sets are compared with popcount: use the instruction (every
# x86-64 CPU since 2008 has it) rather than libgcc's bit loop.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mpopcnt ACTPOLY_HAVE_MPOPCNT)
if(ACTPOLY_HAVE_MPOPCNT AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options(-mpopcnt)
endif()

if(ACTPOLY_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(geometry)
add_subdirectory(backends)
add_subdirectory(legs)
add_subdirectory(wrench)
add_subdirectory(motion)
add_subdirectory(batch)
add_subdirectory(plot)
add_subdirectory(scenario)

# actpoly::actpoly: every library of actpoly, for a project that wants all.
add_library(actpoly_all INTERFACE)
add_library(actpoly::actpoly ALIAS actpoly_all)
target_link_libraries(actpoly_all INTERFACE actpoly::geometry actpoly::backends actpoly::legs actpoly::wrench
  actpoly::motion actpoly::batch actpoly::scenario actpoly::plot)
actpoly_install(actpoly_all actpoly)

add_subdirectory(cli)
if(ACTPOLY_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(tests/support)
add_subdirectory(examples)

# The package: libraries, headers, the CLI, the robot descriptions and
# actpoly-config.cmake for find_package(actpoly).
include(CMakePackageConfigHelpers)
set(ACTPOLY_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/actpoly)
install(EXPORT actpolyTargets NAMESPACE actpoly:: DESTINATION ${ACTPOLY_CMAKE_DIR})
configure_package_config_file(cmake/actpoly-config.cmake.in ${PROJECT_BINARY_DIR}/actpoly-config.cmake
  INSTALL_DESTINATION ${ACTPOLY_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/actpoly-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/actpoly-config.cmake ${PROJECT_BINARY_DIR}/actpoly-config-version.cmake
  DESTINATION ${ACTPOLY_CMAKE_DIR})
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/actpoly/robots)

if(ACTPOLY_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ACTPOLY_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
