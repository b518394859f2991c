<launch>
  <!-- Mapping and planning on a recorded bag (rover.launch record:=true), on a laptop: cloud
       assembly, elevation map, traversability, planner, customiser and console run on simulated
       time; no drivers, no transform publishers (the bag carries tf and tf_static). See
       docs/replay.md. -->
  <arg name="bag" default="" doc="the bag file to play (required; rosbag play refuses an empty one)"/>
  <arg name="rate" default="1" doc="playback speed factor"/>
  <arg name="start_delay_s" default="2" doc="wait before playing, so every node is subscribed"/>
  <arg name="rviz" default="false" doc="also open the operator's rviz"/>
  <arg name="method" default="auto"/>
  <arg name="unknown_is_obstacle" default="true"/>

  <param name="/use_sim_time" value="true"/>
  <include file="$(find rover_turn_assist)/launch/rover.launch">
    <arg name="live" value="false"/>
    <arg name="sweep_on_start" value="false"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="unknown_is_obstacle" value="$(arg unknown_is_obstacle)"/>
  </include>
  <node pkg="rosbag" type="play" name="player" required="true"
        args="--clock --delay $(arg start_delay_s) --rate $(arg rate) $(arg bag)"/>
  <include file="$(find rover_turn_assist)/launch/operator.launch">
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
</launch>
