# Run by ctest (tests/install/CMakeLists.txt) as a script:
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DCONSUMER_DIR=... -DGENERATOR=... -DCXX=...
#         -DBUILD_TYPE=... -DFLAGS=... -DHAVE_CLI=ON|OFF -DVERSION=... -P install_test.cmake
# 1. cmake --install BUILD_DIR --prefix WORK_DIR/prefix
# 2. configures, builds and runs consumer/ with find_package(foothold) from that prefix;
# 3. compiles consumer/main.cpp with the flags of `pkg-config --cflags --libs foothold` and runs
#    it;
# 4. runs the installed CLI (foothold --version) when it was built.
# Any failing step fails the test with the step's output.

function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${name}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

run_step("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(file include/foothold/fitting/patch_fit.h include/foothold/cloud/point_cloud.h
             include/foothold/pcl/point_cloud_pcl.h)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "install: ${prefix}/${file} is missing")
  endif()
endforeach()
# Internal headers (src/) are not installed.
foreach(file include/foothold/io/lzf.h include/foothold/fitting/convex_hull.h
             include/foothold/fitting/cell_overlap.h include/foothold/fitting/inscribed_quad.h)
  if(EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "install: ${prefix}/${file} is an internal header, installed")
  endif()
endforeach()

# find_package(foothold) from the prefix.
run_step("configure consumer" ${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${WORK_DIR}/consumer"
  -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX}
  "-DCMAKE_CXX_FLAGS=${FLAGS}" "-DCMAKE_PREFIX_PATH=${prefix}" -DFOOTHOLD_EXPECTED_VERSION=${VERSION})
run_step("build consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/consumer")
run_step("run consumer" "${WORK_DIR}/consumer/foothold_consumer")
message(STATUS "${step_output}")

# pkg-config from the prefix (the .pc file is found by PKG_CONFIG_PATH; its prefix is relative
# to its own folder).
file(GLOB_RECURSE pc_files "${prefix}/*/foothold.pc")
list(LENGTH pc_files pc_count)
if(NOT pc_count EQUAL 1)
  message(FATAL_ERROR "pkg-config: expected one foothold.pc under ${prefix}, found '${pc_files}'")
endif()
get_filename_component(pc_dir "${pc_files}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
run_step("pkg-config --modversion" pkg-config --modversion foothold)
string(STRIP "${step_output}" pc_version)
if(NOT pc_version STREQUAL VERSION)
  message(FATAL_ERROR "pkg-config: version ${pc_version}, expected ${VERSION}")
endif()
run_step("pkg-config --cflags --libs" pkg-config --cflags --libs foothold)
string(STRIP "${step_output}" pc_flags)
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
separate_arguments(extra_flags UNIX_COMMAND "${FLAGS}")
run_step("compile with pkg-config" ${CXX} -O1 ${extra_flags} "${CONSUMER_DIR}/main.cpp"
  -o "${WORK_DIR}/foothold_consumer_pc" ${pc_flags})
run_step("run pkg-config consumer" "${WORK_DIR}/foothold_consumer_pc")

if(HAVE_CLI)
  run_step("installed CLI" "${prefix}/bin/foothold" --version)
  string(STRIP "${step_output}" cli_version)
  if(NOT cli_version MATCHES "${VERSION}")
    message(FATAL_ERROR "installed CLI: --version printed '${cli_version}'")
  endif()
endif()
