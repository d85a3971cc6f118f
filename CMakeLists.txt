cmake_minimum_required(VERSION 3.22)
project(foothold VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FOOTHOLD_BUILD_TESTS "Build the unit and integration tests" ON)
option(FOOTHOLD_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(FOOTHOLD_BUILD_CLI "Build the foothold command-line tool" ON)
option(FOOTHOLD_BUILD_PYTHON "Build the Python module (python/) when pybind11 and numpy are found" ON)
# The views inline npm's three.js; the CLI and the Python module draw maps and need them.
option(FOOTHOLD_BUILD_VIEWER "Build the HTML and PNG views (view/)" ON)
# ROS 1 (Debian's packages; scripts/setup.sh installs them): bags into the CLI, and foothold_node.
set(FOOTHOLD_BUILD_ROS AUTO CACHE STRING
    "Build the ROS 1 parts (src/ros/: bags; apps/foothold_node/): AUTO (what is found), ON (all required) or OFF")
set_property(CACHE FOOTHOLD_BUILD_ROS PROPERTY STRINGS AUTO ON OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CompilerOptions)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
set(FOOTHOLD_WITH_ROS OFF)
if(FOOTHOLD_BUILD_ROS STREQUAL "ON")
  find_package(Ros1 REQUIRED)
  set(FOOTHOLD_WITH_ROS ON)
elseif(FOOTHOLD_BUILD_ROS STREQUAL "AUTO")
  find_package(Ros1 QUIET)
  set(FOOTHOLD_WITH_ROS ${Ros1_FOUND})
elseif(NOT FOOTHOLD_BUILD_ROS STREQUAL "OFF")
  message(FATAL_ERROR "FOOTHOLD_BUILD_ROS = ${FOOTHOLD_BUILD_ROS}: must be AUTO, ON or OFF")
endif()
# foothold_node needs roscpp too (Ros1::node), and the views (its markers).
set(FOOTHOLD_WITH_ROS_NODE OFF)
if(FOOTHOLD_WITH_ROS AND Ros1_NODE_FOUND AND FOOTHOLD_BUILD_VIEWER)
  set(FOOTHOLD_WITH_ROS_NODE ON)
elseif(FOOTHOLD_BUILD_ROS STREQUAL "ON")
  message(FATAL_ERROR "FOOTHOLD_BUILD_ROS=ON: foothold_node needs roscpp, tf2_ros and "
                      "visualization_msgs (scripts/setup.sh installs them) and "
                      "FOOTHOLD_BUILD_VIEWER=ON")
endif()
if(FOOTHOLD_WITH_ROS_NODE)
  message(STATUS "ROS 1: found (foothold::ros: bags in the CLI; foothold_node)")
elseif(FOOTHOLD_WITH_ROS)
  message(STATUS "ROS 1: found (foothold::ros: bags in the CLI); foothold_node not built: "
                 "roscpp, tf2_ros or visualization_msgs missing, or FOOTHOLD_BUILD_VIEWER=OFF")
else()
  message(STATUS "ROS 1: not built (FOOTHOLD_BUILD_ROS=${FOOTHOLD_BUILD_ROS}; scripts/setup.sh "
                 "installs Debian's ROS 1 packages): no bags")
endif()

include(EmbedFile)
if(FOOTHOLD_BUILD_VIEWER)
  # The HTML viewer inlines three.js: the npm package three@0.147.0 (the last release that ships
  # the classic build/three.min.js together with examples/js/controls/OrbitControls.js).
  set(FOOTHOLD_THREEJS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/build/npm/node_modules/three" CACHE PATH
      "The npm package three@0.147.0, installed by scripts/setup.sh")
  if(NOT EXISTS "${FOOTHOLD_THREEJS_DIR}/build/three.min.js" OR
     NOT EXISTS "${FOOTHOLD_THREEJS_DIR}/examples/js/controls/OrbitControls.js")
    message(FATAL_ERROR "three.js (npm three@0.147.0) is missing from ${FOOTHOLD_THREEJS_DIR}. "
                        "Run scripts/setup.sh, which installs it with npm (or point "
                        "FOOTHOLD_THREEJS_DIR at an installed three@0.147.0).")
  endif()
  file(READ "${FOOTHOLD_THREEJS_DIR}/package.json" FOOTHOLD_THREEJS_PACKAGE)
  if(NOT FOOTHOLD_THREEJS_PACKAGE MATCHES "\"version\": \"0\\.147\\.0\"")
    message(FATAL_ERROR "${FOOTHOLD_THREEJS_DIR} is not three@0.147.0: run scripts/setup.sh")
  endif()
endif()

# The library: one target per area (src/<area>/*.cpp, headers in include/foothold/<area>/), each
# linking only the areas it may use (cmake/Layers.cmake), and a build step per area that fails
# when one of its files includes a header of an area it may not use (cmake/CheckIncludes.cmake).
# The areas are object libraries; foothold::foothold, the one target a consumer links, is the
# library made of all of them.
include(Layers)
add_library(foothold)
add_library(foothold::foothold ALIAS foothold)
set(FOOTHOLD_AREA_TARGETS "")
foreach(area ${FOOTHOLD_AREAS})
  if((area STREQUAL "view" AND NOT FOOTHOLD_BUILD_VIEWER) OR
     (area STREQUAL "ros" AND NOT FOOTHOLD_WITH_ROS))
    continue()
  endif()
  file(GLOB_RECURSE area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.cpp)
  file(GLOB_RECURSE area_headers CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/include/foothold/${area}/*.h
       ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.h)
  if(NOT area_sources AND NOT area_headers)
    continue()  # an area of the rules without code yet
  endif()
  set(stamp "${CMAKE_CURRENT_BINARY_DIR}/layers/${area}.checked")
  add_custom_command(
    OUTPUT "${stamp}"
    COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} -DAREA=${area} -DSTAMP=${stamp}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/CheckIncludes.cmake
    DEPENDS ${area_sources} ${area_headers} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/CheckIncludes.cmake
            ${CMAKE_CURRENT_SOURCE_DIR}/cmake/Layers.cmake
    COMMENT "Checking the includes of ${area}/"
    VERBATIM)
  if(NOT area_sources)
    add_custom_target(foothold_${area}_includes ALL DEPENDS "${stamp}")  # header-only (pcl/)
    continue()
  endif()
  if(area STREQUAL "ros")
    # Its own library over foothold (the areas it uses are in foothold) and ROS's libraries.
    # ROS 1's message headers do not compile as C++20: src/ros/ros1/ is built as C++17, and
    # only it includes them (src/ros/ros1/ros1_bag.h).
    set(ros1_sources ${area_sources})
    list(FILTER ros1_sources INCLUDE REGEX "/src/ros/ros1/")
    list(FILTER area_sources EXCLUDE REGEX "/src/ros/ros1/")
    add_library(foothold_ros1 OBJECT ${ros1_sources})
    foothold_set_target_options(foothold_ros1 STANDARD 17)
    target_link_libraries(foothold_ros1 PRIVATE Ros1::bag)
    add_library(foothold_ros STATIC ${area_sources} $<TARGET_OBJECTS:foothold_ros1> "${stamp}")
    add_library(foothold::ros ALIAS foothold_ros)
    foothold_set_target_options(foothold_ros)
    target_include_directories(foothold_ros PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(foothold_ros PUBLIC foothold PRIVATE Ros1::bag)
    continue()
  endif()
  add_library(foothold_${area} OBJECT ${area_sources} "${stamp}")
  foothold_set_target_options(foothold_${area})
  target_include_directories(foothold_${area}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(foothold_${area} PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
  foreach(used ${FOOTHOLD_AREA_USES_${area}})
    if(TARGET foothold_${used})
      target_link_libraries(foothold_${area} PUBLIC foothold_${used})
    endif()
  endforeach()
  target_sources(foothold PRIVATE $<TARGET_OBJECTS:foothold_${area}>)
  list(APPEND FOOTHOLD_AREA_TARGETS foothold_${area})
endforeach()
target_compile_definitions(foothold_common PRIVATE FOOTHOLD_VERSION="${PROJECT_VERSION}")
target_link_libraries(foothold_common PRIVATE Threads::Threads)
target_link_libraries(foothold_fitting PRIVATE nanoflann::nanoflann)
target_link_libraries(foothold_io PRIVATE PNG::PNG)
target_link_libraries(foothold_pipeline PRIVATE yaml-cpp)
target_link_libraries(foothold_plan PRIVATE yaml-cpp)  # the robot file
if(FOOTHOLD_BUILD_VIEWER)
  target_link_libraries(foothold_view PRIVATE PNG::PNG)
  foothold_embed_file(foothold_view "${FOOTHOLD_THREEJS_DIR}/build/three.min.js" kThreeMinJs)
  foothold_embed_file(foothold_view
                      "${FOOTHOLD_THREEJS_DIR}/examples/js/controls/OrbitControls.js"
                      kOrbitControlsJs)
  foothold_embed_file(foothold_view "${CMAKE_CURRENT_SOURCE_DIR}/src/view/viewer.js" kViewerJs)
endif()
foothold_set_target_options(foothold)
set_target_properties(foothold PROPERTIES LINKER_LANGUAGE CXX)
target_include_directories(foothold
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(foothold PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                               PRIVATE PNG::PNG Threads::Threads yaml-cpp)

if(FOOTHOLD_BUILD_CLI AND NOT FOOTHOLD_BUILD_VIEWER)
  message(STATUS "CLI: draws maps (run --view, --png), needs FOOTHOLD_BUILD_VIEWER=ON; not built")
elseif(FOOTHOLD_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  file(GLOB FOOTHOLD_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/foothold/*.cpp)
  # Bags: read with foothold::ros where ROS 1 is built, else refused with the reason.
  if(FOOTHOLD_WITH_ROS)
    list(FILTER FOOTHOLD_CLI_SOURCES EXCLUDE REGEX "/bag_input_none\\.cpp$")
  else()
    list(FILTER FOOTHOLD_CLI_SOURCES EXCLUDE REGEX "/bag_input_ros\\.cpp$")
  endif()
  add_executable(foothold_cli ${FOOTHOLD_CLI_SOURCES})
  set_target_properties(foothold_cli PROPERTIES OUTPUT_NAME foothold)
  foothold_set_target_options(foothold_cli)
  target_link_libraries(foothold_cli PRIVATE foothold CLI11::CLI11)
  if(FOOTHOLD_WITH_ROS)
    target_link_libraries(foothold_cli PRIVATE foothold_ros)
  endif()
  target_compile_definitions(foothold_cli PRIVATE FOOTHOLD_VERSION="${PROJECT_VERSION}")
endif()

# foothold_node (apps/foothold_node/): its ROS side (ros1/) is C++17 behind a header of plain
# types, like src/ros/ros1/; the rest, a library the tests link too, is C++20.
if(FOOTHOLD_WITH_ROS_NODE)
  add_library(foothold_node_core STATIC apps/foothold_node/frame_processor.cpp
                                        apps/foothold_node/node_options.cpp)
  foothold_set_target_options(foothold_node_core)
  target_include_directories(foothold_node_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps/foothold_node)
  target_link_libraries(foothold_node_core PUBLIC foothold)
  add_library(foothold_node_ros1 OBJECT apps/foothold_node/ros1/node_io.cpp)
  foothold_set_target_options(foothold_node_ros1 STANDARD 17)
  target_include_directories(foothold_node_ros1 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/apps/foothold_node
                                                        ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(foothold_node_ros1 PRIVATE Ros1::node)
  add_executable(foothold_node apps/foothold_node/main.cpp $<TARGET_OBJECTS:foothold_node_ros1>)
  foothold_set_target_options(foothold_node)
  # main.cpp converts the doorway's plain types with src/ros/ros1_convert.h (foothold_ros).
  target_include_directories(foothold_node PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(foothold_node PRIVATE foothold_node_core foothold_ros Ros1::node
                                              Threads::Threads)
  # The ROS package "foothold" in the build tree, build/ros/foothold/: its manifest, the launch
  # file and the node (roslaunch finds it with ROS_PACKAGE_PATH=build/ros).
  set(FOOTHOLD_ROS_PACKAGE_DIR "${PROJECT_BINARY_DIR}/ros/foothold")
  configure_file(apps/foothold_node/package.xml.in "${FOOTHOLD_ROS_PACKAGE_DIR}/package.xml" @ONLY)
  configure_file(apps/foothold_node/launch/foothold.launch
                 "${FOOTHOLD_ROS_PACKAGE_DIR}/launch/foothold.launch" COPYONLY)
  set_target_properties(foothold_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                 "${FOOTHOLD_ROS_PACKAGE_DIR}")
endif()

# cmake --install: library, headers, CLI, CMake package and pkg-config file (cmake/Install.cmake).
include(Install)

if(FOOTHOLD_BUILD_PYTHON AND NOT FOOTHOLD_BUILD_VIEWER)
  message(STATUS "Python module: binds the views, needs FOOTHOLD_BUILD_VIEWER=ON; not built")
elseif(FOOTHOLD_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(FOOTHOLD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(FOOTHOLD_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(FOOTHOLD_FUZZ)
  add_subdirectory(fuzz)
endif()
