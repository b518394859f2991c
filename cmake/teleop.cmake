# teleop: delay relay, operator console, scripted operator, launch files, rviz configuration.
rta_core_library(rover_turn_assist_teleop src/teleop/relay_rules.cpp src/teleop/console_logic.cpp
  src/teleop/mission_options.cpp src/teleop/execution_view.cpp src/teleop/operator_console_config.cpp
  src/teleop/delay_relay_config.cpp)
# The execution view samples maneuvers with the customiser's path geometry (area maneuvers).
target_link_libraries(rover_turn_assist_teleop rover_turn_assist_maneuvers)

add_library(rover_turn_assist_teleop_ros src/nodes/delay_relay_node.cpp src/nodes/operator_console_node.cpp
  src/nodes/operator_script.cpp)
rta_ros_target(rover_turn_assist_teleop_ros)
target_link_libraries(rover_turn_assist_teleop_ros rover_turn_assist_teleop rover_turn_assist_node_params
  rover_turn_assist_ros_io)

add_executable(delay_relay_node src/nodes/delay_relay_node_main.cpp)
target_link_libraries(delay_relay_node rover_turn_assist_teleop_ros)
add_executable(operator_console_node src/nodes/operator_console_node_main.cpp)
target_link_libraries(operator_console_node rover_turn_assist_teleop_ros)
add_executable(operator_script src/nodes/operator_script_main.cpp)
target_link_libraries(operator_script rover_turn_assist_teleop_ros)
# Debian packages no static_transform_publisher; the launch files use this for map -> odom.
install(TARGETS delay_relay_node operator_console_node operator_script RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS rover_turn_assist_teleop_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  rta_add_gtest(teleop_unit_test SOURCES test/unit/teleop/delay_queue_test.cpp test/unit/teleop/relay_rules_test.cpp
    test/unit/teleop/console_logic_test.cpp test/unit/teleop/mission_options_test.cpp
    test/unit/teleop/execution_view_test.cpp test/unit/teleop/operator_console_config_test.cpp
    test/unit/teleop/delay_relay_config_test.cpp LIBS rover_turn_assist_teleop)
  rta_add_rostest_gtest(teleop_delay_relay_rostest TEST test/ros/teleop_delay_relay.test
    SOURCES test/ros/teleop_delay_relay_rostest.cpp LIBS rover_turn_assist_teleop_ros)
  rta_add_rostest_gtest(teleop_operator_console_rostest TEST test/ros/teleop_operator_console.test
    SOURCES test/ros/teleop_operator_console_rostest.cpp LIBS rover_turn_assist_teleop_ros)
  rta_add_rostest_gtest(rviz_goal_rostest TEST test/ros/rviz_goal.test SOURCES test/ros/rviz_goal_rostest.cpp)
  # The refusal test reads its screenshots' pixels.
  target_include_directories(rviz_goal_rostest SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(rviz_goal_rostest opencv_core opencv_imgcodecs)
  if(TARGET ackermann_path_customiser_node AND TARGET cell_decomposition_planner_node)
    add_rostest(test/ros/rviz_goal_preview.test DEPENDENCIES rviz_goal_rostest)
    add_rostest(test/ros/rviz_goal_refusal.test DEPENDENCIES rviz_goal_rostest)
    # Every goal answered: refusals with their codes, directly and behind the 5 s delay relay.
    add_rostest(test/ros/maneuver_refusal.test DEPENDENCIES operator_script)
    add_rostest(test/ros/maneuver_refusal_delay.test DEPENDENCIES operator_script delay_relay_node)
  endif()
endif()

# rover.launch, sim.launch and calibrate.launch start every area's nodes: the whole launch folder is
# checked only in a build where all of those executables exist (areas build independently).
set(RTA_TELEOP_PIPELINE ON)
foreach(exe rover_sim urg_tilt_scan_node c167_bridge_node cloud_assembler_node mount_calibration_node
    elevation_mapper_node cell_decomposition_planner_node ackermann_path_customiser_node)
  if(NOT TARGET ${exe})
    set(RTA_TELEOP_PIPELINE OFF)
  endif()
endforeach()
if(RTA_TELEOP_PIPELINE)
  # End-to-end goal -> preview latency (issue 10); starts the planner and customiser itself.
  add_executable(bench_teleop bench/bench_teleop.cpp)
  target_compile_options(bench_teleop PRIVATE -O3)
  rta_ros_target(bench_teleop)
  rta_source_dir(bench_teleop)
  target_link_libraries(bench_teleop rover_turn_assist_planning rover_turn_assist_ros_io)
  # Issue 16's sweeps end to end in rover_sim (bench/bench_sim.launch): sweep time, map latency, coverage.
  add_executable(bench_sim bench/bench_sim.cpp)
  target_compile_options(bench_sim PRIVATE -O3)
  rta_ros_target(bench_sim)
  rta_source_dir(bench_sim)
  target_link_libraries(bench_sim rover_turn_assist_ros_io)
endif()
if(CATKIN_ENABLE_TESTING)
  if(RTA_TELEOP_PIPELINE)
    roslaunch_add_file_check(launch)
    # The whole pipeline in rover_sim's corridor_turn, confirmed by the console and behind a delay.
    rta_add_rostest_gtest(e2e_corridor_turn_rostest TEST test/ros/e2e_corridor_turn.test
      SOURCES test/ros/e2e_corridor_turn_rostest.cpp LIBS rover_turn_assist_teleop_ros)
    add_rostest(test/ros/e2e_corridor_turn_delay.test DEPENDENCIES e2e_corridor_turn_rostest)
    add_rostest(test/ros/e2e_t_junction.test DEPENDENCIES e2e_corridor_turn_rostest)
    add_rostest(test/ros/e2e_boulder_ground.test DEPENDENCIES e2e_corridor_turn_rostest)
    # Issue 16: the same sweep stopping and moving, both maps against the scene (box tops, rocks, terrain).
    rta_add_rostest_gtest(sweep_accuracy_rostest TEST test/ros/sweep_accuracy_box_field.test
      SOURCES test/ros/sweep_accuracy_rostest.cpp LIBS rover_turn_assist_sim)
    add_rostest(test/ros/sweep_accuracy_mars_yard.test DEPENDENCIES sweep_accuracy_rostest)
    # The fused map's memory (issue 17): turning around at the end of a long dead end.
    rta_add_rostest_gtest(e2e_memory_rostest TEST test/ros/e2e_dead_end_memory.test
      SOURCES test/ros/e2e_memory_rostest.cpp LIBS rover_turn_assist_teleop_ros)
    # A chain of goals through the pebble field (issue 23).
    rta_add_rostest_gtest(e2e_goal_chain_rostest TEST test/ros/e2e_pebbles.test
      SOURCES test/ros/e2e_goal_chain_rostest.cpp LIBS rover_turn_assist_teleop_ros)
    # A 10 m drive with turns in mars_yard on the remembered map (issue 17).
    add_rostest(test/ros/e2e_mars_yard_drive.test DEPENDENCIES e2e_goal_chain_rostest)
  else()
    roslaunch_add_file_check(launch/operator.launch)
  endif()
endif()
