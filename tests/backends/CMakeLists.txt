actpoly_add_test(backends_test
  SOURCES
    conformance_test.cc
  LIBS actpoly::backends actpoly_test_checks)
