# Installs the library (with its headers), the CLI, a CMake package and a pkg-config file:
#   <prefix>/include/foothold/...                    the public headers (foothold/pcl/ included:
#                                                     it compiles only where PCL is installed)
#   <prefix>/<libdir>/libfoothold.a (or .so)
#   <prefix>/bin/foothold                            the CLI (FOOTHOLD_BUILD_CLI)
#   <prefix>/bin/foothold_node, <prefix>/share/foothold/   the ROS 1 node and its package
#   <prefix>/<libdir>/cmake/foothold/                find_package(foothold) -> foothold::foothold
#   <prefix>/<libdir>/pkgconfig/foothold.pc          pkg-config --cflags --libs foothold
# Both package files are relocatable: they find the prefix from their own location, so
# `cmake --install build --prefix DIR` works for any DIR.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FOOTHOLD_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/foothold")
get_target_property(FOOTHOLD_LIBRARY_TYPE foothold TYPE)

set_target_properties(foothold PROPERTIES EXPORT_NAME foothold)
install(TARGETS foothold EXPORT footholdTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/foothold"
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
if(TARGET foothold_cli)
  install(TARGETS foothold_cli EXPORT footholdTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# foothold_node and its ROS package (roslaunch foothold foothold.launch, with
# ROS_PACKAGE_PATH=<prefix>/share): <prefix>/share/foothold/{package.xml, launch/, foothold_node
# (a link to <prefix>/bin/foothold_node, where roslaunch looks for it)}.
if(TARGET foothold_node)
  install(TARGETS foothold_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES "${PROJECT_BINARY_DIR}/ros/foothold/package.xml"
    DESTINATION ${CMAKE_INSTALL_DATADIR}/foothold)
  install(FILES "${PROJECT_SOURCE_DIR}/apps/foothold_node/launch/foothold.launch"
    DESTINATION ${CMAKE_INSTALL_DATADIR}/foothold/launch)
  file(RELATIVE_PATH FOOTHOLD_NODE_LINK "/prefix/${CMAKE_INSTALL_DATADIR}/foothold"
       "/prefix/${CMAKE_INSTALL_BINDIR}/foothold_node")
  install(CODE "file(CREATE_LINK \"${FOOTHOLD_NODE_LINK}\"
    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/foothold/foothold_node\"
    SYMBOLIC)")
endif()

install(EXPORT footholdTargets NAMESPACE foothold:: FILE footholdTargets.cmake
  DESTINATION ${FOOTHOLD_CMAKE_INSTALL_DIR})
configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/footholdConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/footholdConfig.cmake"
  INSTALL_DESTINATION ${FOOTHOLD_CMAKE_INSTALL_DIR})
# 0.x: a minor version may break the API.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/footholdConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/footholdConfig.cmake"
              "${PROJECT_BINARY_DIR}/footholdConfigVersion.cmake"
  DESTINATION ${FOOTHOLD_CMAKE_INSTALL_DIR})

# pkg-config: the prefix relative to <prefix>/<libdir>/pkgconfig. A static library also needs
# its private dependencies at link time (libpng, yaml-cpp), so they are public requirements
# then; -pthread is in Libs for the library's worker threads.
file(RELATIVE_PATH FOOTHOLD_PC_PREFIX_FROM_PCFILEDIR
  "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" FOOTHOLD_PC_PREFIX_FROM_PCFILEDIR
  "${FOOTHOLD_PC_PREFIX_FROM_PCFILEDIR}")
if(FOOTHOLD_LIBRARY_TYPE STREQUAL "STATIC_LIBRARY")
  set(FOOTHOLD_PC_REQUIRES "eigen3 nlohmann_json libpng yaml-cpp")
  set(FOOTHOLD_PC_REQUIRES_PRIVATE "")
else()
  set(FOOTHOLD_PC_REQUIRES "eigen3 nlohmann_json")
  set(FOOTHOLD_PC_REQUIRES_PRIVATE "libpng yaml-cpp")
endif()
configure_file("${CMAKE_CURRENT_LIST_DIR}/foothold.pc.in" "${PROJECT_BINARY_DIR}/foothold.pc"
  @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/foothold.pc"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
