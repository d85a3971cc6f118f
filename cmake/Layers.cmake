# The library's areas, lowest first, and the areas each may use (its own always). One table for
# both rules the build enforces: each area's library target links only the areas listed here
# (CMakeLists.txt), and each area's files may include only their headers (CheckIncludes.cmake,
# run as a build step of the area's target). The README's layout table shows the same rules.

set(FOOTHOLD_AREAS common geometry cloud patch fitting contact io map scene pipeline plan mapping
                   view pcl ros)
set(FOOTHOLD_AREA_USES_common "")
set(FOOTHOLD_AREA_USES_geometry common)
set(FOOTHOLD_AREA_USES_cloud common geometry)
set(FOOTHOLD_AREA_USES_patch common geometry cloud)
set(FOOTHOLD_AREA_USES_fitting common geometry cloud patch)
set(FOOTHOLD_AREA_USES_contact common geometry cloud patch)
set(FOOTHOLD_AREA_USES_io common geometry cloud patch)
set(FOOTHOLD_AREA_USES_map common geometry cloud patch fitting contact)
set(FOOTHOLD_AREA_USES_scene common geometry cloud patch io)
set(FOOTHOLD_AREA_USES_pipeline common geometry cloud patch fitting contact io map)
set(FOOTHOLD_AREA_USES_plan common geometry cloud patch fitting contact io map pipeline)
set(FOOTHOLD_AREA_USES_mapping common geometry cloud patch fitting contact io map pipeline)
set(FOOTHOLD_AREA_USES_view common geometry cloud patch fitting contact io map scene pipeline)
# The optional PCL adapter (header only, include/foothold/pcl/): PCL clouds into the pipeline.
set(FOOTHOLD_AREA_USES_pcl common geometry cloud patch fitting contact io map pipeline)
# The optional ROS 1 area (include/foothold/ros/, src/ros/): bags' clouds and transforms. It is
# its own library, foothold::ros, linked to ROS's (cmake/FindRos1.cmake), not part of foothold.
set(FOOTHOLD_AREA_USES_ros common geometry cloud)
