<launch>
  <!-- The whole system on one machine: rover_sim's emulated URG-04LX and C167 on pseudo-terminals,
       rover.launch on those links and operator.launch (rviz, optional delay relay). -->
  <arg name="scene" default="corridor_turn" doc="config/scenes/NAME.yaml or a scene file path"/>
  <arg name="urg_link" default="/tmp/$(anon rover_sim_urg)"/>
  <arg name="c167_link" default="/tmp/$(anon rover_sim_c167)"/>
  <arg name="sim_args" default="" doc="more rover_sim flags, e.g. --truth-file PATH --seed 3"/>
  <arg name="rviz" default="true"/>
  <arg name="delay_s" default="0"/>
  <arg name="auto_execute" default="false"/>
  <arg name="method" default="auto"/>
  <arg name="methods" default="[auto, seven_atomic, six_atomic, smooth, lattice, turn, shift, reeds_shepp]"/>
  <arg name="sweep_on_start" default="true"/>
  <arg name="continuous_sweeps" default="false"/>
  <arg name="unknown_is_obstacle" default="true"/>
  <arg name="record" default="false" doc="record the sensor and odometry streams (docs/replay.md)"/>
  <arg name="bag_prefix" default="rover"/>

  <!-- The emulated URG-04LX carries the range error the thesis measured (3.3.2), so the range
       calibration in config/outdoor_merlin.yaml (true = 0.9867 * measured + 2.432 mm) undoes it:
       measured = (true - 0.002432) / 0.9867. -->
  <arg name="range_error_args" default="--range-gain-error 1.013479 --range-offset-error-m -0.002465"/>
  <node pkg="rover_turn_assist" type="rover_sim" name="rover_sim" required="true"
        args="--scene $(arg scene) --urg-link $(arg urg_link) --c167-link $(arg c167_link) $(arg range_error_args) $(arg sim_args)"/>
  <include file="$(find rover_turn_assist)/launch/rover.launch">
    <arg name="urg_port" value="$(arg urg_link)"/>
    <arg name="c167_port" value="$(arg c167_link)"/>
    <arg name="auto_execute" value="$(arg auto_execute)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="methods" value="$(arg methods)"/>
    <arg name="sweep_on_start" value="$(arg sweep_on_start)"/>
    <arg name="continuous_sweeps" value="$(arg continuous_sweeps)"/>
    <arg name="unknown_is_obstacle" value="$(arg unknown_is_obstacle)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="bag_prefix" value="$(arg bag_prefix)"/>
  </include>
  <include file="$(find rover_turn_assist)/launch/operator.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="delay_s" value="$(arg delay_s)"/>
  </include>
</launch>
