find_package(GTest REQUIRED)
include(GoogleTest)
# PCL's io links VTK, whose VTK::mpi target needs MPI::MPI_C; without it the generate step fails
# as soon as a *_pcl_test links PCL. Finding MPI's C component needs the C language; where MPI is
# not installed an empty stand-in target lets the tests link.
enable_language(C)
find_package(MPI QUIET COMPONENTS C)
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(PCL 1.10 QUIET COMPONENTS common io)

set(FOOTHOLD_REAL_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/real" CACHE PATH
    "Folder of the real sensor clouds the tests read (never copied into the repository)")

# The test code itself is compiled at -O1 in optimized builds: it halves the compile time of a
# test file (22.5 s -> 10.3 s for footstep_planner_test.cpp at -O3 -> -O1 on the 2-core VM), and
# the tests' time is spent in the library under test, which keeps the build's optimization.
function(foothold_set_test_optimization target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
endfunction()

file(GLOB SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(foothold_test_support STATIC ${SUPPORT_SOURCES})
foothold_set_target_options(foothold_test_support)
foothold_set_test_optimization(foothold_test_support)
target_include_directories(foothold_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(foothold_test_support PUBLIC foothold GTest::gtest GTest::gtest_main)
target_compile_definitions(foothold_test_support PRIVATE
  FOOTHOLD_REAL_DATA_DIR="${FOOTHOLD_REAL_DATA_DIR}"
  FOOTHOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOOTHOLD_BINARY_DIR="${PROJECT_BINARY_DIR}")

# The ROS tests' C++17 support (tests/ros/support/: ROS 1's headers do not compile as C++20).
if(TARGET foothold_ros)
  file(GLOB ROS1_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros/support/*.cpp)
  add_library(foothold_test_ros1 STATIC ${ROS1_SUPPORT_SOURCES})
  foothold_set_target_options(foothold_test_ros1 STANDARD 17)
  target_include_directories(foothold_test_ros1 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                PRIVATE ${PROJECT_SOURCE_DIR}/src)
  # Linked by the tests with foothold_ros, whose C++20 requirement must not reach it.
  target_link_libraries(foothold_test_ros1 PRIVATE Ros1::bag INTERFACE foothold_ros)
endif()

# One executable per test file, named after its path: tests/patch/patch_test.cpp -> patch_patch_test.
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${TEST_SOURCES})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "\\.cpp$" "" name ${rel})
  string(REPLACE "/" "_" name ${name})
  if(FOOTHOLD_SANITIZE_MODE STREQUAL "thread" AND NOT name MATCHES "_threads_test$")
    continue()  # ThreadSanitizer builds only the tests that run several threads
  endif()
  if(NOT FOOTHOLD_BUILD_VIEWER AND name MATCHES "^view_|_view_test$")
    continue()  # the views are not built (FOOTHOLD_BUILD_VIEWER=OFF)
  endif()
  if(name MATCHES "^cli_|^ros_cli_" AND NOT TARGET foothold_cli)
    continue()  # the CLI is not built
  endif()
  if(name MATCHES "^ros_" AND NOT TARGET foothold_ros)
    continue()  # ROS 1 is not built (FOOTHOLD_BUILD_ROS)
  endif()
  if(name MATCHES "_pcl_test$" AND (NOT PCL_FOUND OR FOOTHOLD_SANITIZE))
    # PCL is only a peer to compare against; its comparisons run in the plain build.
    message(STATUS "PCL not found or sanitized build: skipping ${name}")
    continue()
  endif()
  add_executable(${name} ${source})
  foothold_set_target_options(${name})
  foothold_set_test_optimization(${name})
  target_link_libraries(${name} PRIVATE foothold_test_support)
  # Tests may also test the library's internal headers (src/<area>/*.h).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  if(name MATCHES "_pcl_test$")
    target_include_directories(${name} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
    target_link_libraries(${name} PRIVATE ${PCL_LIBRARIES})
  endif()
  if(name MATCHES "^view_")
    target_link_libraries(${name} PRIVATE PNG::PNG)  # the view tests decode PNGs
  endif()
  if(name MATCHES "^ros_")
    target_link_libraries(${name} PRIVATE foothold_test_ros1)
  endif()
  if(name MATCHES "^cli_|^ros_cli_")
    add_dependencies(${name} foothold_cli)
    target_compile_definitions(${name} PRIVATE FOOTHOLD_CLI_PATH="$<TARGET_FILE:foothold_cli>")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The include rules' check (cmake/CheckIncludes.cmake) fails on a planted wrong include.
add_test(NAME cmake_check_includes
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/check_includes
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_includes_test.cmake)

# Installing and consuming the package (tests/install/), and the Python module's pytest tests
# (tests/python/, when python/ built the module).
if(NOT FOOTHOLD_SANITIZE_MODE STREQUAL "thread")
  add_subdirectory(install)  # ThreadSanitizer builds run only the *_threads_test tests
endif()
if(TARGET foothold_python)
  add_subdirectory(python)
endif()
