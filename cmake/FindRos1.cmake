# Finds the ROS 1 libraries that Debian 12 ships for reading bags (apt: librosbag-storage-dev,
# pluginlib-dev, libtf2-dev, libtf2-msgs-dev, libsensor-msgs-dev, libstd-msgs-dev,
# libgeometry-msgs-dev; scripts/setup.sh installs them) and defines, when all are found,
#   Ros1::bag   rosbag_storage, tf2, rostime, cpp_common, roscpp_serialization, console_bridge:
#               reading bags and their transforms (src/ros/)
# and sets Ros1_FOUND; and, when roscpp, tf2_ros and visualization_msgs are found too (apt:
# libroscpp-dev, libtf2-ros-dev, libvisualization-msgs-dev),
#   Ros1::node  roscpp, rosconsole, tf2_ros and the message headers: foothold_node
# and sets Ros1_NODE_FOUND. Debian's catkin CMake configs need catkin and ament to load, and its
# pkg-config files name packages that have no .pc file (pluginlib, geometry_msgs), so the headers
# and libraries are found one by one here instead.
include(FindPackageHandleStandardArgs)

find_path(Ros1_INCLUDE_DIR rosbag/bag.h)
# rosbag/bag.h includes Debian's pluginlib (pluginlib-dev, ROS 2's), whose headers are one folder
# deeper, each in a folder of its package's name, as are those it includes.
find_path(Ros1_PLUGINLIB_INCLUDE_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
find_path(Ros1_CLASS_LOADER_INCLUDE_DIR class_loader/multi_library_class_loader.hpp
          PATH_SUFFIXES class_loader)
find_path(Ros1_RCPPUTILS_INCLUDE_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
find_path(Ros1_RCUTILS_INCLUDE_DIR rcutils/types.h PATH_SUFFIXES rcutils)
find_path(Ros1_AMENT_INDEX_INCLUDE_DIR ament_index_cpp/get_package_prefix.hpp
          PATH_SUFFIXES ament_index_cpp)
find_path(Ros1_MESSAGES_INCLUDE_DIR sensor_msgs/PointCloud2.h)
find_path(Ros1_TF2_INCLUDE_DIR tf2/buffer_core.h)
find_path(Ros1_TF2_MSGS_INCLUDE_DIR tf2_msgs/TFMessage.h)
set(Ros1_BAG_LIBRARY_NAMES rosbag_storage tf2 rostime cpp_common roscpp_serialization
                           console_bridge)
set(Ros1_LIBRARY_VARS "")
foreach(name ${Ros1_BAG_LIBRARY_NAMES})
  find_library(Ros1_${name}_LIBRARY ${name})
  list(APPEND Ros1_LIBRARY_VARS Ros1_${name}_LIBRARY)
endforeach()
find_package_handle_standard_args(Ros1
  REQUIRED_VARS Ros1_INCLUDE_DIR Ros1_PLUGINLIB_INCLUDE_DIR Ros1_CLASS_LOADER_INCLUDE_DIR
                Ros1_RCPPUTILS_INCLUDE_DIR Ros1_RCUTILS_INCLUDE_DIR Ros1_AMENT_INDEX_INCLUDE_DIR
                Ros1_MESSAGES_INCLUDE_DIR Ros1_TF2_INCLUDE_DIR
                Ros1_TF2_MSGS_INCLUDE_DIR ${Ros1_LIBRARY_VARS})

if(Ros1_FOUND AND NOT TARGET Ros1::bag)
  add_library(Ros1::bag INTERFACE IMPORTED)
  # An imported target's include folders are system folders (-isystem): ROS's headers are not
  # -Wall -Wextra clean.
  set_target_properties(Ros1::bag PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
    "${Ros1_INCLUDE_DIR};${Ros1_PLUGINLIB_INCLUDE_DIR};${Ros1_CLASS_LOADER_INCLUDE_DIR};${Ros1_RCPPUTILS_INCLUDE_DIR};${Ros1_RCUTILS_INCLUDE_DIR};${Ros1_AMENT_INDEX_INCLUDE_DIR}")
  foreach(name ${Ros1_BAG_LIBRARY_NAMES})
    target_link_libraries(Ros1::bag INTERFACE "${Ros1_${name}_LIBRARY}")
  endforeach()
endif()

# The node's part: roscpp and its tf2 listener, and the markers' and the map's messages.
find_path(Ros1_ROSCPP_INCLUDE_DIR ros/ros.h)
find_path(Ros1_TF2_ROS_INCLUDE_DIR tf2_ros/transform_listener.h)
find_path(Ros1_VISUALIZATION_MSGS_INCLUDE_DIR visualization_msgs/MarkerArray.h)
find_path(Ros1_STD_MSGS_INCLUDE_DIR std_msgs/String.h)
set(Ros1_NODE_LIBRARY_NAMES roscpp rosconsole xmlrpcpp tf2_ros boost_system boost_thread)
set(Ros1_NODE_LIBRARY_VARS "")
foreach(name ${Ros1_NODE_LIBRARY_NAMES})
  find_library(Ros1_${name}_LIBRARY ${name})
  list(APPEND Ros1_NODE_LIBRARY_VARS Ros1_${name}_LIBRARY)
endforeach()
set(Ros1_NODE_FOUND FALSE)
if(Ros1_FOUND AND Ros1_ROSCPP_INCLUDE_DIR AND Ros1_TF2_ROS_INCLUDE_DIR AND
   Ros1_VISUALIZATION_MSGS_INCLUDE_DIR AND Ros1_STD_MSGS_INCLUDE_DIR)
  set(Ros1_NODE_FOUND TRUE)
  foreach(var ${Ros1_NODE_LIBRARY_VARS})
    if(NOT ${var})
      set(Ros1_NODE_FOUND FALSE)
    endif()
  endforeach()
endif()
if(Ros1_NODE_FOUND AND NOT TARGET Ros1::node)
  add_library(Ros1::node INTERFACE IMPORTED)
  target_link_libraries(Ros1::node INTERFACE Ros1::bag)
  foreach(name ${Ros1_NODE_LIBRARY_NAMES})
    target_link_libraries(Ros1::node INTERFACE "${Ros1_${name}_LIBRARY}")
  endforeach()
endif()
