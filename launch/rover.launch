<launch>
  <!-- Everything that runs on the rover's PC104: drivers, mapping, planning and the operator
       console (confirmation and execution stay on board; the ground station only sends goals and
       decisions). See docs/teleop.md for the two-machine setup. -->
  <arg name="urg_port" default="/dev/ttyACM0" doc="URG-04LX serial port (or rover_sim's pty link)"/>
  <arg name="c167_port" default="/dev/ttyS0" doc="C167 base serial port (or rover_sim's pty link)"/>
  <arg name="urdf" default="$(find rover_turn_assist)/urdf/outdoor_merlin.urdf"/>
  <arg name="calibration" default=""
       doc="laser mount correction; empty: the one calibrate.launch wrote to $ROS_HOME/rover_turn_assist/calibration.yaml, else config/calibration.yaml"/>
  <arg name="vehicle_config" default="$(find rover_turn_assist)/config/outdoor_merlin.yaml"/>
  <arg name="filters" default="$(find rover_turn_assist)/config/elevation_filters.yaml"/>
  <arg name="method" default="auto" doc="customiser's default maneuver method"/>
  <arg name="methods" default="[auto, seven_atomic, six_atomic, smooth, lattice, turn, shift, reeds_shepp]"
       doc="methods offered by the console's Replan menu"/>
  <arg name="auto_execute" default="false" doc="execute previews without the operator's confirmation"/>
  <arg name="sweep_on_start" default="true" doc="take one tilt sweep as soon as the laser is up"/>
  <arg name="continuous_sweeps" default="false"/>
  <arg name="unknown_is_obstacle" default="true"
       doc="planner and customiser: unknown cells block paths (false lets maneuvers swing through unmapped space)"/>
  <arg name="live" default="true"
       doc="false: no drivers and no transform publishers, everything they send comes from a bag (launch/replay.launch)"/>
  <arg name="record" default="false" doc="record what offline mapping and planning need (docs/replay.md)"/>
  <arg name="bag_prefix" default="rover"
       doc="rosbag record -o prefix; relative to ROS_HOME (~/.ros), a timestamp is appended"/>

  <param name="robot_description"
         command="$(find rover_turn_assist)/scripts/calibrated_urdf $(arg urdf) $(arg calibration)"/>
  <!-- Each top-level section of the vehicle configuration is the private namespace of the node
       of the same name. -->
  <rosparam command="load" file="$(arg vehicle_config)"/>

  <!-- REP-105: map -> odom is the identity until a localisation source publishes it. -->
  <node if="$(arg live)" pkg="tf2_ros" type="static_transform_publisher" name="map_to_odom" args="0 0 0 0 0 0 map odom"/>
  <node if="$(arg live)" pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <node if="$(arg live)" pkg="rover_turn_assist" type="urg_tilt_scan_node" name="urg_tilt_scan" respawn="true">
    <param name="port" value="$(arg urg_port)"/>
    <param name="tilt/enabled" value="true"/>
    <param name="sweep_on_start" value="$(arg sweep_on_start)"/>
    <param name="continuous_sweeps" value="$(arg continuous_sweeps)"/>
  </node>
  <node if="$(arg live)" pkg="rover_turn_assist" type="c167_bridge_node" name="c167_bridge" respawn="true">
    <param name="port" value="$(arg c167_port)"/>
  </node>
  <!-- The sensor and odometry streams, as they arrive: launch/replay.launch plays them back. -->
  <node if="$(arg record)" pkg="rosbag" type="record" name="recorder"
        args="-o $(arg bag_prefix) scan sweep joint_states /tf /tf_static odom imu /diagnostics"/>
  <node pkg="rover_turn_assist" type="cloud_assembler_node" name="cloud_assembler"/>
  <node pkg="rover_turn_assist" type="elevation_mapper_node" name="elevation_mapper">
    <rosparam command="load" file="$(arg filters)"/>
  </node>
  <node pkg="rover_turn_assist" type="cell_decomposition_planner_node" name="planner">
    <param name="unknown_is_obstacle" value="$(arg unknown_is_obstacle)"/>
  </node>
  <node pkg="rover_turn_assist" type="ackermann_path_customiser_node" name="customiser">
    <param name="default_method" value="$(arg method)"/>
    <param name="unknown_is_obstacle" value="$(arg unknown_is_obstacle)"/>
  </node>
  <node pkg="rover_turn_assist" type="operator_console_node" name="operator_console">
    <param name="auto_execute" value="$(arg auto_execute)"/>
    <rosparam param="methods" subst_value="true">$(arg methods)</rosparam>
  </node>
</launch>
