# cmake -DCOMMAND="a;b;c" -DEXPECT_EXIT=N [-DEXPECT_STDOUT=regex]
#       [-DEXPECT_STDERR=regex] [-DEXPECT_FILES="f1;f2"] [-DEXPECT_NO_FILE=f]
#       -P run_command.cmake
# Runs COMMAND and fails unless its exit code is EXPECT_EXIT, its stdout
# matches EXPECT_STDOUT, its stderr matches EXPECT_STDERR, the EXPECT_FILES
# exist afresh (each is removed first), nonempty, and a .png among them
# starts with the PNG signature, and EXPECT_NO_FILE does not exist. Every
# expectation is checked here, so a test that runs this script must not set
# PASS_REGULAR_EXPRESSION (which would pass on the printed output alone,
# whatever the exit code). An empty expectation checks nothing; an empty
# EXPECT_EXIT matches no exit code. Tests call it through actpoly_cli_test
# (tests/CMakeLists.txt).
if(NOT "${EXPECT_NO_FILE}" STREQUAL "")
  file(REMOVE "${EXPECT_NO_FILE}")
endif()
foreach(f IN LISTS EXPECT_FILES)
  file(REMOVE "${f}")
endforeach()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT code EQUAL EXPECT_EXIT)
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_EXIT}")
endif()
if(NOT "${EXPECT_STDOUT}" STREQUAL "" AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}'")
endif()
if(NOT "${EXPECT_STDERR}" STREQUAL "" AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}'")
endif()
foreach(f IN LISTS EXPECT_FILES)
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "${f} was not written")
  endif()
  file(SIZE "${f}" size)
  if(size EQUAL 0)
    message(FATAL_ERROR "${f} is empty")
  endif()
  if(f MATCHES "\\.png$")
    file(READ "${f}" signature LIMIT 8 HEX)
    if(NOT signature STREQUAL "89504e470d0a1a0a")
      message(FATAL_ERROR "${f} is not a PNG (it starts with ${signature})")
    endif()
  endif()
endforeach()
if(NOT "${EXPECT_NO_FILE}" STREQUAL "" AND EXISTS "${EXPECT_NO_FILE}")
  message(FATAL_ERROR "${EXPECT_NO_FILE} was written although the command failed")
endif()
