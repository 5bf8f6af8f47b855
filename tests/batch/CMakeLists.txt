actpoly_add_test(batch_test
  SOURCES stance_batch_test.cc
  LIBS actpoly::batch actpoly::backends actpoly_wrench_cases)
target_compile_definitions(batch_test PRIVATE ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
