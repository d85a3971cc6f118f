# install_consumer: installs this build into a temporary prefix, builds the consumer project in
# consumer/ against it with find_package(foothold) and with pkg-config, and runs both
# (install_test.cmake). It needs the library and the CLI built (ctest does not build them).
set(FOOTHOLD_INSTALL_TEST_FLAGS "")
if(FOOTHOLD_SANITIZE_MODE STREQUAL "address")
  set(FOOTHOLD_INSTALL_TEST_FLAGS "-fsanitize=address,undefined -fno-sanitize-recover=all")
endif()
set(FOOTHOLD_INSTALL_TEST_CLI OFF)
if(TARGET foothold_cli)
  set(FOOTHOLD_INSTALL_TEST_CLI ON)
endif()
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DFLAGS=${FOOTHOLD_INSTALL_TEST_FLAGS}
    -DHAVE_CLI=${FOOTHOLD_INSTALL_TEST_CLI}
    -DVERSION=${PROJECT_VERSION}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
