<launch>
  <!-- bench_teleop: the planner and the customiser as rover.launch runs them; the benchmark
       itself publishes the map, the rover's pose and the goals. -->
  <param name="robot_description" textfile="$(find rover_turn_assist)/urdf/outdoor_merlin.urdf"/>
  <rosparam command="load" file="$(find rover_turn_assist)/config/outdoor_merlin.yaml"/>
  <node pkg="rover_turn_assist" type="cell_decomposition_planner_node" name="planner"/>
  <node pkg="rover_turn_assist" type="ackermann_path_customiser_node" name="customiser"/>
</launch>
