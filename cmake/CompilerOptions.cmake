# One place for warnings and sanitizers, applied to every foothold target.
function(foothold_set_target_options target)
  # STANDARD 17: only src/ros/ros1/ and the ROS tests' support, whose ROS 1 headers do not
  # compile as C++20.
  cmake_parse_arguments(ARG "" "STANDARD" "" ${ARGN})
  if(NOT ARG_STANDARD)
    set(ARG_STANDARD 20)
  endif()
  target_compile_features(${target} PUBLIC cxx_std_${ARG_STANDARD})
  set_target_properties(${target} PROPERTIES CXX_STANDARD ${ARG_STANDARD})
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports a false -Wrestrict on `const char* + std::string&&` at -O2 and above
    # (GCC bug 105329, fixed in GCC 13).
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

# FOOTHOLD_SANITIZE: OFF; ON or "address" (AddressSanitizer + UndefinedBehaviorSanitizer); "thread"
# (ThreadSanitizer; tests/CMakeLists.txt then builds only the *_threads_test executables).
set(FOOTHOLD_SANITIZE OFF CACHE STRING "Sanitizers: OFF, ON or address (ASan + UBSan), thread (TSan)")
set_property(CACHE FOOTHOLD_SANITIZE PROPERTY STRINGS OFF ON address thread)
string(TOLOWER "${FOOTHOLD_SANITIZE}" FOOTHOLD_SANITIZE_MODE)
if(FOOTHOLD_SANITIZE_MODE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(FOOTHOLD_SANITIZE_MODE STREQUAL "address" OR FOOTHOLD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(FOOTHOLD_SANITIZE_MODE address)
else()
  set(FOOTHOLD_SANITIZE_MODE off)
endif()
# Sanitized builds compile at -O1 -g1 whatever the build type: -O1 is the level the sanitizers'
# documentation recommends, line tables (-g1) are all their reports need, and together they halve
# the compile time of -O2 -g (ball_contact.cpp under ASan: 96 s -> 44 s). Added after the build
# type's flags, so these win (GCC and clang take the last -O and -g level).
if(NOT FOOTHOLD_SANITIZE_MODE STREQUAL "off")
  add_compile_options(-O1 -g1)
endif()

# FOOTHOLD_FUZZ: the libFuzzer targets of fuzz/ (clang only; scripts/fuzz.sh builds them in
# build-fuzz). Everything is compiled with the fuzzer's coverage instrumentation and ASan + UBSan;
# the fuzz targets link libFuzzer (-fsanitize=fuzzer, fuzz/CMakeLists.txt).
option(FOOTHOLD_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(FOOTHOLD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FOOTHOLD_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT FOOTHOLD_SANITIZE_MODE STREQUAL "off")
    message(FATAL_ERROR "FOOTHOLD_FUZZ brings its own sanitizers: leave FOOTHOLD_SANITIZE OFF")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
