<launch>
  <!-- Included by sweep_accuracy_*.test: rover_sim (range error undone by the vehicle file's range
       calibration, as in sim.launch) -> c167_bridge_node, urg_tilt_scan_node (no sweep until a goal),
       robot_state_publisher -> cloud_assembler_node (odom) -> elevation_mapper_node (each sweep
       replaces the map). The test sweeps once stopping and once moving and compares both maps
       with the scene. -->
  <arg name="scene"/>
  <arg name="start_pose" doc="X,Y,YAW_DEG as rover_sim takes it"/>
  <arg name="tilt_min_rad"/>
  <arg name="tilt_max_rad"/>
  <arg name="spacing_rad"/>
  <arg name="max_top_error_m"/>
  <arg name="max_height_error_m"/>
  <arg name="max_terrain_error_m"/>
  <arg name="min_box_tops"/>
  <arg name="min_heights"/>
  <arg name="max_face_error_m" default="0.02" doc="faces: median and 90th percentile of |offset|"/>
  <arg name="min_faces"/>
  <arg name="urg_link" value="/tmp/$(anon acc_urg)"/>
  <arg name="c167_link" value="/tmp/$(anon acc_c167)"/>
  <param name="robot_description" textfile="$(find rover_turn_assist)/urdf/outdoor_merlin.urdf"/>
  <rosparam command="load" file="$(find rover_turn_assist)/config/outdoor_merlin.yaml"/>
  <param name="elevation_mapper/fuse_sweeps" value="false"/>
  <node pkg="rover_turn_assist" type="rover_sim" name="rover_sim" required="true"
        args="--scene $(arg scene) --start-pose $(arg start_pose) --urg-link $(arg urg_link) --c167-link $(arg c167_link) --seed 5 --range-gain-error 1.013479 --range-offset-error-m -0.002465"/>
  <node pkg="rover_turn_assist" type="c167_bridge_node" name="c167_bridge">
    <param name="port" value="$(arg c167_link)"/>
  </node>
  <node pkg="rover_turn_assist" type="urg_tilt_scan_node" name="urg_tilt_scan">
    <param name="port" value="$(arg urg_link)"/>
    <param name="sweep_on_start" value="false"/>
  </node>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  <node pkg="rover_turn_assist" type="cloud_assembler_node" name="cloud_assembler">
    <param name="fixed_frame" value="odom"/>
  </node>
  <node pkg="rover_turn_assist" type="elevation_mapper_node" name="elevation_mapper">
    <rosparam command="load" file="$(find rover_turn_assist)/config/elevation_filters.yaml"/>
  </node>
  <test test-name="sweep_accuracy_$(arg scene)" pkg="rover_turn_assist" type="sweep_accuracy_rostest" time-limit="400">
    <param name="scene" value="$(arg scene)"/>
    <rosparam param="start_pose" subst_value="true">[$(arg start_pose)]</rosparam>
    <param name="tilt_min_rad" value="$(arg tilt_min_rad)"/>
    <param name="tilt_max_rad" value="$(arg tilt_max_rad)"/>
    <param name="spacing_rad" value="$(arg spacing_rad)"/>
    <param name="max_top_error_m" value="$(arg max_top_error_m)"/>
    <param name="max_height_error_m" value="$(arg max_height_error_m)"/>
    <param name="max_terrain_error_m" value="$(arg max_terrain_error_m)"/>
    <param name="min_box_tops" value="$(arg min_box_tops)"/>
    <param name="min_heights" value="$(arg min_heights)"/>
    <param name="max_face_error_m" value="$(arg max_face_error_m)"/>
    <param name="min_faces" value="$(arg min_faces)"/>
  </test>
</launch>
