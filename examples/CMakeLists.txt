add_executable(leg_cone_backends leg_cone_backends.cc)
target_link_libraries(leg_cone_backends PRIVATE actpoly::backends actpoly_test_cases)
actpoly_target_warnings(leg_cone_backends)

add_executable(hyq_stance hyq_stance.cc)
target_link_libraries(hyq_stance PRIVATE actpoly::wrench actpoly::backends)
actpoly_target_warnings(hyq_stance)
foreach(example urdf_robot redundant_leg)
  add_executable(${example} ${example}.cc)
  target_link_libraries(${example} PRIVATE actpoly::wrench actpoly::backends actpoly::legs)
  actpoly_target_warnings(${example})
endforeach()

if(ACTPOLY_BUILD_TESTS)
  add_test(NAME Examples.HyQStance COMMAND hyq_stance)
  add_test(NAME Examples.LegConeBackends COMMAND leg_cone_backends)
  add_test(NAME Examples.UrdfRobot COMMAND urdf_robot ${PROJECT_SOURCE_DIR}/robots)
  add_test(NAME Examples.RedundantLeg COMMAND redundant_leg ${PROJECT_SOURCE_DIR}/robots)
endif()

# find_package(actpoly) from an installed tree: install into the build
# directory, then configure, build and run examples/consumer against it.
if(ACTPOLY_BUILD_TESTS)
  set(prefix ${PROJECT_BINARY_DIR}/test-install)
  add_test(NAME Package.Installs COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
  set_tests_properties(Package.Installs PROPERTIES FIXTURES_SETUP installed)
  set(consumer_flags "")
  if(ACTPOLY_SANITIZE)  # the installed static libraries need the sanitizer runtimes
    set(consumer_flags "-fsanitize=address,undefined")
  endif()
  add_test(NAME Package.ConsumerFindsBuildsAndRuns
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/consumer
            ${PROJECT_BINARY_DIR}/consumer --build-generator ${CMAKE_GENERATOR}
            --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                            "-DCMAKE_CXX_FLAGS=${consumer_flags}"
            --test-command consumer)
  set_tests_properties(Package.ConsumerFindsBuildsAndRuns PROPERTIES FIXTURES_REQUIRED installed)
endif()
