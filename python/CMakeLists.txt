# The Python module `foothold` (pybind11): the package folder <build>/python/foothold/ holds
# __init__.py, the extension _foothold*.so, the type stubs __init__.pyi and py.typed. Use it with
# PYTHONPATH=<build>/python, or `cmake --install` it into FOOTHOLD_PYTHON_INSTALL_DIR.
#
# Built when pybind11 (Debian pybind11-dev) and a Python 3 interpreter that imports numpy are
# found, and not in FOOTHOLD_SANITIZE builds (an ASan-instrumented extension needs the ASan
# runtime preloaded into the interpreter). The interpreter is Python_EXECUTABLE when set, else
# the first of `python3` on PATH and /usr/bin/python3 that imports numpy (a python3 from pyenv
# or a virtual environment may lack Debian's python3-numpy).
if(FOOTHOLD_SANITIZE)
  message(STATUS "Python module: not built in sanitized builds (FOOTHOLD_SANITIZE)")
  return()
endif()

if(NOT Python_EXECUTABLE)
  find_program(FOOTHOLD_PATH_PYTHON3 NAMES python3 NO_CACHE)
  foreach(candidate ${FOOTHOLD_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE rc
                      OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(Python_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python of the foothold module")
        break()
      endif()
    endif()
  endforeach()
endif()
if(NOT Python_EXECUTABLE)
  message(STATUS "Python module: no python3 that imports numpy; not built")
  return()
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
if(NOT Python_FOUND)
  message(STATUS "Python module: no Python development files for ${Python_EXECUTABLE}; not built")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python module: pybind11 not found; not built")
  return()
endif()
message(STATUS "Python module: pybind11 ${pybind11_VERSION}, ${Python_EXECUTABLE}")

# The extension links the static library (made of the areas' objects) into a shared object.
set_target_properties(foothold ${FOOTHOLD_AREA_TARGETS} PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(FOOTHOLD_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/foothold")
file(GLOB FOOTHOLD_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimization (a slow link of the whole library, and GCC 12 reports
# false -Wstringop-overflow warnings from libstdc++ during it); visibility stays hidden.
pybind11_add_module(foothold_python MODULE NO_EXTRAS ${FOOTHOLD_PYTHON_SOURCES})
foothold_set_target_options(foothold_python)
target_link_libraries(foothold_python PRIVATE foothold)
set_target_properties(foothold_python PROPERTIES OUTPUT_NAME _foothold
  LIBRARY_OUTPUT_DIRECTORY "${FOOTHOLD_PYTHON_PACKAGE_DIR}")

# The pure-Python part of the package, copied next to the extension.
set(FOOTHOLD_PYTHON_FILES __init__.py __init__.pyi py.typed dask.py)
foreach(file ${FOOTHOLD_PYTHON_FILES})
  add_custom_command(TARGET foothold_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different
            "${CMAKE_CURRENT_SOURCE_DIR}/foothold/${file}" "${FOOTHOLD_PYTHON_PACKAGE_DIR}/${file}"
    VERBATIM)
endforeach()
# Re-copy when only a Python file changed.
set_property(TARGET foothold_python APPEND PROPERTY LINK_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/foothold/__init__.py"
  "${CMAKE_CURRENT_SOURCE_DIR}/foothold/__init__.pyi"
  "${CMAKE_CURRENT_SOURCE_DIR}/foothold/dask.py")

set(FOOTHOLD_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE PATH
    "Where `cmake --install` puts the Python package foothold/ (relative to the prefix)")
install(TARGETS foothold_python LIBRARY DESTINATION "${FOOTHOLD_PYTHON_INSTALL_DIR}/foothold")
foreach(file ${FOOTHOLD_PYTHON_FILES})
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/foothold/${file}"
          DESTINATION "${FOOTHOLD_PYTHON_INSTALL_DIR}/foothold")
endforeach()
