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
  if(name MATCHES "^node_" AND NOT name MATCHES "_threads_test$" AND
     NOT TARGET foothold_node_core)
    continue()  # foothold_node is not built (its threads tests test header-only parts)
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
  if(name MATCHES "^node_")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/apps/foothold_node)
    if(TARGET foothold_node_core)
      target_link_libraries(${name} PRIVATE foothold_node_core)
    endif()
  endif()
  if(name MATCHES "^cli_|^ros_cli_")
    add_dependencies(${name} foothold_cli)
    target_compile_definitions(${name} PRIVATE FOOTHOLD_CLI_PATH="$<TARGET_FILE:foothold_cli>")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# foothold_node end to end (tests/node/test_foothold_node.py): a ROS master, the node, and the
# real bag played into it, with Debian's python3 (rospy, rosbag; scripts/setup.sh installs them).
if(TARGET foothold_node)
  find_program(FOOTHOLD_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(FOOTHOLD_ROSMASTER rosmaster)
  find_program(FOOTHOLD_ROSBAG rosbag)
  find_program(FOOTHOLD_ROSLAUNCH roslaunch)
  set(rc 1)
  if(FOOTHOLD_ROS_PYTHON AND FOOTHOLD_ROSMASTER AND FOOTHOLD_ROSBAG AND FOOTHOLD_ROSLAUNCH)
    execute_process(COMMAND ${FOOTHOLD_ROS_PYTHON} -c
                            "import pytest, rospy, rosbag, roslaunch, std_msgs.msg, tf2_msgs.msg, visualization_msgs.msg"
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(rc EQUAL 0)
    add_test(NAME node_foothold_node_e2e
      COMMAND ${FOOTHOLD_ROS_PYTHON} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/node/test_foothold_node.py
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(node_foothold_node_e2e PROPERTIES TIMEOUT 300 ENVIRONMENT
      "FOOTHOLD_NODE_PATH=$<TARGET_FILE:foothold_node>;FOOTHOLD_ROS_PACKAGE_PATH=${PROJECT_BINARY_DIR}/ros;FOOTHOLD_CLI_PATH=$<TARGET_FILE:foothold_cli>;FOOTHOLD_DEFAULT_REAL_DATA=${FOOTHOLD_REAL_DATA_DIR};PYTHONDONTWRITEBYTECODE=1")
  elseif(FOOTHOLD_BUILD_ROS STREQUAL "ON")
    message(FATAL_ERROR "FOOTHOLD_BUILD_ROS=ON: foothold_node's test needs rosmaster, rosbag, "
                        "roslaunch and Debian's python3 with pytest, rospy, rosbag, std_msgs and "
                        "visualization_msgs (scripts/setup.sh installs them)")
  else()
    message(STATUS "foothold_node's end-to-end test: no rosmaster, rosbag, roslaunch or rospy; "
                   "not added")
  endif()
endif()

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
