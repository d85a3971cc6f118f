# The include check (cmake/CheckIncludes.cmake) on a planted tree: a patch/ file that includes
# only what patch/ may use passes; one that includes pipeline/ (a higher area) fails the check,
# which names the file, the line, the include and the rule.
#   cmake -DSOURCE_DIR=<foothold source> -DWORK_DIR=<scratch folder> -P planted_include_test.cmake
set(tree "${WORK_DIR}/tree")
file(REMOVE_RECURSE "${tree}")
file(COPY "${SOURCE_DIR}/cmake/CheckIncludes.cmake" "${SOURCE_DIR}/cmake/Layers.cmake"
     DESTINATION "${tree}/cmake")
file(WRITE "${tree}/include/foothold/patch/planted.h"
     "#pragma once\n#include <vector>\n#include \"foothold/geometry/pose.h\"\n")
file(WRITE "${tree}/src/patch/planted.cpp"
     "#include \"foothold/patch/planted.h\"\n#include \"common/parallel_for.h\"\n")

function(check expect_success)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -DROOT=${tree} -DAREA=patch -P ${tree}/cmake/CheckIncludes.cmake
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect_success AND NOT result EQUAL 0)
    message(FATAL_ERROR "allowed includes failed the check:\n${out}${err}")
  elseif(NOT expect_success AND result EQUAL 0)
    message(FATAL_ERROR "a planted wrong include passed the check")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

check(TRUE)
file(APPEND "${tree}/src/patch/planted.cpp" "\n#include \"foothold/pipeline/pipeline.h\"\n")
check(FALSE)
string(REGEX REPLACE "[ \t\r\n]+" " " output "${output}")
set(expected "src/patch/planted.cpp:4: #include \"foothold/pipeline/pipeline.h\": patch/ may not "
             "use pipeline/")
string(CONCAT expected ${expected})
string(FIND "${output}" "${expected}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the check's message does not name the planted include:\n${output}")
endif()
# An internal header of a higher area ("map/..." under src/) is caught as well.
file(WRITE "${tree}/src/patch/planted.cpp" "#include \"map/internal.h\"\n")
check(FALSE)
