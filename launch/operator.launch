<launch>
  <!-- The ground station: rviz on rviz/operator.rviz and, with delay_s > 0, the delay relay that
       stands in for the Earth-Mars link. With a delay, rviz runs in namespace operator_ns and every
       topic it uses crosses the relay (tf is not relayed: see docs/teleop.md). -->
  <arg name="rviz" default="true"/>
  <arg name="rviz_config" default="$(find rover_turn_assist)/rviz/operator.rviz"/>
  <arg name="delay_s" default="0" doc="one-way delay of the simulated link [s]"/>
  <arg name="operator_ns" default="operator"/>
  <arg name="urdf" default="$(find rover_turn_assist)/urdf/outdoor_merlin.urdf"/>
  <arg name="calibration" default=""/>
  <arg name="delayed" value="$(eval float(arg('delay_s')) > 0)"/>

  <node if="$(eval arg('rviz') and not arg('delayed'))" pkg="rviz" type="rviz" name="operator_rviz"
        args="-d $(arg rviz_config)"/>

  <group if="$(arg delayed)">
    <node pkg="rover_turn_assist" type="delay_relay_node" name="delay_relay">
      <param name="delay_s" value="$(arg delay_s)"/>
      <param name="operator_ns" value="$(arg operator_ns)"/>
      <rosparam param="uplink">
        [move_base_simple/goal, operator_command, operator_console/feedback]
      </rosparam>
      <rosparam param="downlink">
        [sweep, sweep_cloud, elevation_map, traversability, ground_knowledge, elevation_mesh, elevation_cloud, holonomic_path, decomposition,
         ackermann_path, maneuver_markers, maneuver_preview, maneuver_refusal, operator_status,
         operator_console/update, operator_console/update_full, operator_console/progress,
         operator_console/execution]
      </rosparam>
    </node>
    <group ns="$(arg operator_ns)">
      <param name="robot_description"
             command="$(find rover_turn_assist)/scripts/calibrated_urdf $(arg urdf) $(arg calibration)"/>
      <node if="$(arg rviz)" pkg="rviz" type="rviz" name="operator_rviz" args="-d $(arg rviz_config)"/>
    </group>
  </group>
</launch>
