<?xml version="1.0"?>
<!-- foothold_node on a PointCloud2 topic (docs/ros.md has every parameter):
       roslaunch foothold foothold.launch points:=/velodyne_points world_frame:=odom
     It publishes ~markers (visualization_msgs/MarkerArray, for RViz) and the latched ~map
     (std_msgs/String: the map file's JSON). -->
<launch>
  <arg name="points" default="points" doc="The sensor_msgs/PointCloud2 topic"/>
  <arg name="foot" default="rect:0.20x0.10" doc="rect:LxW (a flat sole, m) or sphere:R (m)"/>
  <arg name="config" default="" doc="A YAML pipeline config (config/default.yaml); empty: defaults"/>
  <arg name="world_frame" default="" doc="Each cloud's pose from tf in this frame; up is its +z"/>
  <arg name="mode" default="frames" doc="frames (a map per cloud) or map (one map over them)"/>
  <arg name="every" default="1" doc="Work on every K-th cloud"/>
  <arg name="threads" default="0" doc="The pipeline's worker threads; 0: all cores"/>
  <arg name="seeds" default="0" doc="Seeds per cloud; 0: the config's (300)"/>
  <arg name="region_m" default="5.0" doc="In map mode, the rolling region's radius (m)"/>
  <arg name="marker_resolution" default="6" doc="Rings of each patch's marker mesh (1 to 64)"/>
  <arg name="name" default="foothold" doc="The node's name: its topics are /NAME/markers, /NAME/map"/>
  <node pkg="foothold" type="foothold_node" name="$(arg name)" output="screen" required="true">
    <remap from="points" to="$(arg points)"/>
    <param name="foot" value="$(arg foot)"/>
    <param name="config" value="$(arg config)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="every" value="$(arg every)"/>
    <param name="threads" value="$(arg threads)"/>
    <param name="seeds" value="$(arg seeds)"/>
    <param name="region_m" value="$(arg region_m)"/>
    <param name="marker_resolution" value="$(arg marker_resolution)"/>
  </node>
</launch>
