<launch>
  <!-- Laser mount calibration (docs/cloud.md, "Calibration procedure"): the rover stands still on a
       flat horizontal floor; one tilt sweep is assembled in base_link and mount_calibration_node
       (~calibrate_on_start) fits the mount to the floor, logs the result and writes
       calibration_file; calibrate_mount stays available for further runs.
       sim:=true (default) runs rover_sim; sim:=false uses the real rover on urg_port / c167_port.
       Afterwards restart the rover's launch files: robot_description is built by
       scripts/calibrated_urdf from calibration_file, so the corrected mount appears in tf. -->
  <arg name="sim" default="true"/>
  <arg name="scene" default="flat_floor" doc="rover_sim scene"/>
  <arg name="mount_roll_deg" default="2.0" doc="rover_sim: injected mount roll"/>
  <arg name="mount_yaw_deg" default="1.5" doc="rover_sim: injected mount yaw"/>
  <arg name="urg_port" default="/dev/ttyACM0" doc="real rover: URG-04LX serial port"/>
  <arg name="c167_port" default="/dev/ttyUSB0" doc="real rover: C167 serial port"/>
  <arg name="calibration_file" default=""
       doc="written on success; empty: $ROS_HOME/rover_turn_assist/calibration.yaml (composed with the correction in force)"/>
  <arg name="write_file" default="true"/>
  <arg name="sim_urg" value="/tmp/$(anon calibrate_urg)"/>
  <arg name="sim_c167" value="/tmp/$(anon calibrate_c167)"/>

  <rosparam command="load" file="$(find rover_turn_assist)/config/outdoor_merlin.yaml"/>
  <param name="robot_description"
         command="$(find rover_turn_assist)/scripts/calibrated_urdf $(find rover_turn_assist)/urdf/outdoor_merlin.urdf $(arg calibration_file)"/>

  <node if="$(arg sim)" pkg="rover_turn_assist" type="rover_sim" name="rover_sim" required="true"
        args="--scene $(arg scene) --urg-link $(arg sim_urg) --c167-link $(arg sim_c167) --mount-roll-deg $(arg mount_roll_deg) --mount-yaw-deg $(arg mount_yaw_deg)"/>

  <node pkg="rover_turn_assist" type="c167_bridge_node" name="c167_bridge" output="screen">
    <param name="port" value="$(arg sim_c167)" if="$(arg sim)"/>
    <param name="port" value="$(arg c167_port)" unless="$(arg sim)"/>
  </node>
  <node pkg="rover_turn_assist" type="urg_tilt_scan_node" name="urg_tilt_scan" output="screen">
    <param name="port" value="$(arg sim_urg)" if="$(arg sim)"/>
    <param name="port" value="$(arg urg_port)" unless="$(arg sim)"/>
    <param name="tilt/enabled" value="true"/>
    <param name="continuous_sweeps" value="true"/>
    <!-- rover_sim has no range error unless asked: the real sensor's correction would add one -->
    <param name="range_gain" value="1.0" if="$(arg sim)"/>
    <param name="range_offset" value="0.0" if="$(arg sim)"/>
  </node>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  <node pkg="rover_turn_assist" type="cloud_assembler_node" name="cloud_assembler" output="screen">
    <param name="fixed_frame" value="base_link"/>
  </node>
  <node pkg="rover_turn_assist" type="mount_calibration_node" name="mount_calibration" output="screen">
    <param name="calibration_file" value="$(arg calibration_file)"/>
    <param name="calibrate_on_start" value="true"/>
    <param name="write_file" value="$(arg write_file)"/>
    <param name="sweep_timeout_s" value="120"/>
  </node>
</launch>
