# Fails when a file of an area includes a header of an area it may not use (Layers.cmake):
#   cmake -DROOT=<source root> -DAREA=<area> [-DSTAMP=<file>] -P cmake/CheckIncludes.cmake
# The area's files are include/foothold/<area>/**.h and src/<area>/**.{h,cpp}. A quoted include
# "foothold/<x>/..." (public) or "<x>/..." (an internal header under src/) names area x; other
# includes (system headers, a file beside the includer) are not checked. Every violation is
# reported as file:line: the include, and the areas the file may use. On success STAMP is
# touched, so that the build reruns the check only when a file of the area changes.
cmake_minimum_required(VERSION 3.22)
include("${CMAKE_CURRENT_LIST_DIR}/Layers.cmake")
if(NOT DEFINED ROOT OR NOT DEFINED AREA)
  message(FATAL_ERROR "CheckIncludes.cmake needs -DROOT=<source root> -DAREA=<area>")
endif()
if(NOT AREA IN_LIST FOOTHOLD_AREAS)
  message(FATAL_ERROR "CheckIncludes.cmake: AREA = ${AREA}: not an area of Layers.cmake")
endif()
set(allowed ${AREA} ${FOOTHOLD_AREA_USES_${AREA}})
file(GLOB_RECURSE files "${ROOT}/include/foothold/${AREA}/*.h" "${ROOT}/src/${AREA}/*.h"
     "${ROOT}/src/${AREA}/*.cpp")
set(violations "")
foreach(file ${files})
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  file(READ "${file}" text)
  foreach(line ${lines})
    string(REGEX MATCH "\"([^\"]+)\"" quoted "${line}")
    set(header "${CMAKE_MATCH_1}")
    string(REGEX REPLACE "^foothold/" "" rest "${header}")
    string(REGEX MATCH "^([a-z_]+)/" first "${rest}")
    set(used "${CMAKE_MATCH_1}")
    if(used STREQUAL "" OR NOT used IN_LIST FOOTHOLD_AREAS OR used IN_LIST allowed)
      continue()
    endif()
    string(FIND "${text}" "${line}" offset)
    string(SUBSTRING "${text}" 0 ${offset} before)
    string(REGEX MATCHALL "\n" breaks "${before}")
    list(LENGTH breaks number)
    math(EXPR number "${number} + 1")
    file(RELATIVE_PATH shown "${ROOT}" "${file}")
    string(REPLACE ";" ", " may "${allowed}")
    string(APPEND violations "\n  ${shown}:${number}: #include \"${header}\": ${AREA}/ may not "
                             "use ${used}/ (it may use ${may})")
  endforeach()
endforeach()
if(NOT violations STREQUAL "")
  message(FATAL_ERROR "include rules (cmake/Layers.cmake) broken:${violations}")
endif()
if(DEFINED STAMP)
  file(TOUCH "${STAMP}")
endif()
