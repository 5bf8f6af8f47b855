actpoly_add_test(backends_test
  SOURCES
    canonical_form_test.cc
    conformance_test.cc
    dd_backend_test.cc
    regression_test.cc
    registry_test.cc
  LIBS actpoly::backends actpoly_test_checks rapidcheck
  THREADED DdBackendTest.IsSafeToCallFromTwoThreadsAtOnce)

actpoly_add_test(backends_property_test
  SOURCES
    conversion_property_test.cc
    cross_backend_property_test.cc
  LIBS actpoly::backends actpoly_test_checks rapidcheck rapidcheck_gtest)
