# A project outside foothold that uses the installed package (tests/install/install_test.cmake).
cmake_minimum_required(VERSION 3.22)
project(foothold_consumer LANGUAGES CXX)

find_package(foothold ${FOOTHOLD_EXPECTED_VERSION} EXACT REQUIRED)
if(NOT TARGET foothold::foothold_cli)
  message(STATUS "foothold::foothold_cli is not installed")
endif()

add_executable(foothold_consumer main.cpp)
target_link_libraries(foothold_consumer PRIVATE foothold::foothold)
