<launch>
  <!-- bench_sim: the whole system in rover_sim's flat_floor as sim.launch starts it, without rviz
       and without a sweep at start; the benchmark asks for each sweep through the sweep action.
       Each sweep replaces the map (fuse_sweeps false), so every mode's coverage is its own. -->
  <include file="$(find rover_turn_assist)/launch/sim.launch">
    <arg name="scene" value="flat_floor"/>
    <arg name="rviz" value="false"/>
    <arg name="sweep_on_start" value="false"/>
  </include>
  <param name="elevation_mapper/fuse_sweeps" value="false"/>
</launch>
