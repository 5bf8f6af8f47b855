find_package(TBB REQUIRED)
actpoly_add_test(batch_test
  SOURCES parallel_chunks_test.cc stance_batch_test.cc
  LIBS actpoly::batch actpoly::backends actpoly_wrench_cases TBB::tbb
  THREADED "*")
target_include_directories(batch_test PRIVATE ${PROJECT_SOURCE_DIR}/batch/src)
target_compile_definitions(batch_test PRIVATE ACTPOLY_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")

if(ACTPOLY_SANITIZE_THREAD)
  add_executable(race_canary race_canary.cc)
  target_link_libraries(race_canary PRIVATE actpoly::batch TBB::tbb)
  target_include_directories(race_canary PRIVATE ${PROJECT_SOURCE_DIR}/batch/src)
  actpoly_target_warnings(race_canary)
  add_test(NAME Tsan.ARaceBetweenChunksIsReported
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:race_canary>" -DEXPECT_EXIT=66
            "-DEXPECT_STDERR=WARNING: ThreadSanitizer: data race.*race_canary.cc"
            -P ${PROJECT_SOURCE_DIR}/tests/scenario/run_command.cmake)
  set_tests_properties(Tsan.ARaceBetweenChunksIsReported PROPERTIES LABELS threads ENVIRONMENT "TSAN_OPTIONS=exitcode=66")
endif()
