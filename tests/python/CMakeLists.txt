# The Python module's pytest tests: one ctest test per tests/python/test_*.py, run with the
# interpreter the module was built for and PYTHONPATH at the build's package folder.
execute_process(COMMAND "${Python_EXECUTABLE}" -c "import pytest" RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(STATUS "Python tests: ${Python_EXECUTABLE} cannot import pytest; not added")
  return()
endif()
# The tests that compare with the CLI skip when it is not built (FOOTHOLD_BUILD_CLI=OFF).
set(FOOTHOLD_PYTHON_TEST_CLI "")
if(TARGET foothold_cli)
  set(FOOTHOLD_PYTHON_TEST_CLI "FOOTHOLD_CLI_PATH=$<TARGET_FILE:foothold_cli>")
endif()
file(GLOB FOOTHOLD_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${FOOTHOLD_PYTHON_TESTS})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python_${name}
    COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${test_file}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;${FOOTHOLD_PYTHON_TEST_CLI};FOOTHOLD_DEFAULT_REAL_DATA=${FOOTHOLD_REAL_DATA_DIR}")
endforeach()
