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

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CompilerOptions)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)

# The HTML viewer inlines three.js: the npm package three@0.147.0 (the last release that ships the
# classic build/three.min.js together with examples/js/controls/OrbitControls.js).
include(EmbedFile)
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

# The library: every source under src/ (one concept per file).
file(GLOB_RECURSE FOOTHOLD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(foothold ${FOOTHOLD_SOURCES})
add_library(foothold::foothold ALIAS foothold)
foothold_embed_file(foothold "${FOOTHOLD_THREEJS_DIR}/build/three.min.js" kThreeMinJs)
foothold_embed_file(foothold "${FOOTHOLD_THREEJS_DIR}/examples/js/controls/OrbitControls.js"
                    kOrbitControlsJs)
foothold_embed_file(foothold "${CMAKE_CURRENT_SOURCE_DIR}/src/view/viewer.js" kViewerJs)
foothold_set_target_options(foothold)
target_include_directories(foothold
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(foothold PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                               PRIVATE nanoflann::nanoflann PNG::PNG Threads::Threads yaml-cpp)
target_compile_definitions(foothold PRIVATE FOOTHOLD_VERSION="${PROJECT_VERSION}")

if(FOOTHOLD_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  file(GLOB FOOTHOLD_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/foothold/*.cpp)
  add_executable(foothold_cli ${FOOTHOLD_CLI_SOURCES})
  set_target_properties(foothold_cli PROPERTIES OUTPUT_NAME foothold)
  foothold_set_target_options(foothold_cli)
  target_link_libraries(foothold_cli PRIVATE foothold CLI11::CLI11)
  target_compile_definitions(foothold_cli PRIVATE FOOTHOLD_VERSION="${PROJECT_VERSION}")
endif()

# cmake --install: library, headers, CLI, CMake package and pkg-config file (cmake/Install.cmake).
include(Install)

if(FOOTHOLD_BUILD_PYTHON)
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
