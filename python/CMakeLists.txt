# The Python package `actpoly`: the pybind11 extension and the pure-Python
# files, assembled in build/python/actpoly so that PYTHONPATH=build/python
# imports it; installed into dist-packages by `cmake --install`, or built by
# `pip install .` (setup.py), which sets Python3_EXECUTABLE to its own
# interpreter. The default is Debian's, which has numpy and matplotlib.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the extension is built for")
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(actpoly_python src/module.cc src/arguments.cc src/backends.cc src/batch.cc src/feasibility.cc src/geometry.cc
  src/legs.cc src/motion.cc src/plot.cc src/regions.cc src/scenario.cc src/shared_docs.cc src/stance.cc src/wrench.cc)
set_target_properties(actpoly_python PROPERTIES OUTPUT_NAME _actpoly
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/actpoly)
target_link_libraries(actpoly_python PRIVATE actpoly::scenario actpoly::batch actpoly::plot actpoly::wrench actpoly::backends actpoly::legs)
actpoly_target_warnings(actpoly_python)
# GCC 12 at -O2 with the sanitizers warns that pybind11's Eigen caster (a
# header of Debian's pybind11-dev, inlined here) moves an uninitialised
# fixed-size vector; it assigns every entry first. Not our code to change.
target_compile_options(actpoly_python PRIVATE -Wno-maybe-uninitialized)

file(GLOB package_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS actpoly/*.py)
foreach(f IN LISTS package_files)
  configure_file(${f} ${CMAKE_CURRENT_BINARY_DIR}/${f} COPYONLY)
endforeach()

set(ACTPOLY_PYTHON_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages/actpoly)
install(TARGETS actpoly_python LIBRARY DESTINATION ${ACTPOLY_PYTHON_DIR})
install(FILES ${package_files} DESTINATION ${ACTPOLY_PYTHON_DIR})

if(ACTPOLY_BUILD_TESTS)
  set(python_environment "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "MPLBACKEND=Agg"
      "ACTPOLY_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(ACTPOLY_SANITIZE)
    # The interpreter is not instrumented: the sanitizer runtimes must come
    # first, and CPython's own allocations are not ours to leak-check.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_environment "LD_PRELOAD=${asan}:${ubsan}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  if(ACTPOLY_SANITIZE_THREAD)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so OUTPUT_VARIABLE tsan
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_environment "LD_PRELOAD=${tsan}")
  endif()
  add_test(NAME Python.Pytest COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  add_test(NAME Python.HyQDemoExample COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/hyq_demo.py
           ${CMAKE_CURRENT_BINARY_DIR}/hyq_demo_python.png)
  # The learned-versus-exact example at a small size (docs/scale.md has the full one).
  add_test(NAME Python.DaskDatasetExample COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/dataset_dask.py
           --count 20000 --shard-size 5000)
  set_tests_properties(Python.Pytest Python.HyQDemoExample Python.DaskDatasetExample PROPERTIES
                       ENVIRONMENT "${python_environment}")
  if(ACTPOLY_SANITIZE_THREAD)
    # The threaded suite's share of Python: the calls that release the GIL,
    # from several Python threads and on several threads each, and the Dask
    # layer's worker code (tests/test_scale.py; Python.Pytest runs it too).
    add_test(NAME Python.Threads COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
             ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_scale.py)
    set_tests_properties(Python.Threads PROPERTIES LABELS threads ENVIRONMENT "${python_environment}")
  endif()
  if(NOT ACTPOLY_SANITIZE)
    # The package as `pip install .` builds it: a Release build of its own
    # (minutes; not instrumented, so not part of the sanitized suite).
    add_test(NAME Python.PipInstall COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install.py
             ${PROJECT_SOURCE_DIR})
    set_tests_properties(Python.PipInstall PROPERTIES TIMEOUT 1800 ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2")
  endif()
endif()
