# base_protocol: the C167 link (CRC, frames, messages, host device), the C167 emulator used by
# rover_sim, and c167_bridge_node.
rta_core_library(rover_turn_assist_base_protocol src/base_protocol/frame.cpp src/base_protocol/messages.cpp
  src/base_protocol/device.cpp src/base_protocol/odometry.cpp src/base_protocol/maneuver_plan.cpp
  src/base_protocol/twist_command.cpp src/base_protocol/maneuver_executor.cpp src/base_protocol/odometry_covariance.cpp
  src/base_protocol/link_statistics.cpp src/base_protocol/c167_bridge_config.cpp)
target_link_libraries(rover_turn_assist_base_protocol rover_turn_assist_common)

rta_core_library(rover_turn_assist_c167_emulator src/sim/c167_emulator.cpp src/sim/tilt_servo.cpp)
target_link_libraries(rover_turn_assist_c167_emulator rover_turn_assist_base_protocol rover_turn_assist_common)

if(CATKIN_ENABLE_TESTING)
  rta_add_gtest(base_protocol_unit_test SOURCES test/unit/base_protocol/frame_test.cpp
    test/unit/base_protocol/messages_test.cpp test/unit/base_protocol/c167_emulator_test.cpp
    test/unit/base_protocol/device_test.cpp test/unit/base_protocol/odometry_test.cpp
    test/unit/base_protocol/twist_command_test.cpp test/unit/base_protocol/maneuver_executor_test.cpp
    test/unit/base_protocol/odometry_covariance_test.cpp test/unit/base_protocol/c167_bridge_config_test.cpp
    LIBS rover_turn_assist_c167_emulator rover_turn_assist_base_protocol rover_turn_assist_common)
endif()

# ROS layer: c167_bridge_node.
add_library(rover_turn_assist_base_protocol_ros src/nodes/c167_bridge_node.cpp)
rta_ros_target(rover_turn_assist_base_protocol_ros)
target_link_libraries(rover_turn_assist_base_protocol_ros rover_turn_assist_base_protocol rover_turn_assist_node_params
  rover_turn_assist_ros_io)
install(TARGETS rover_turn_assist_base_protocol_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

add_executable(c167_bridge_node src/nodes/c167_bridge_node_main.cpp)
target_link_libraries(c167_bridge_node rover_turn_assist_base_protocol_ros)
install(TARGETS c167_bridge_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  rta_add_rostest_gtest(c167_bridge_config_rostest TEST test/ros/c167_bridge_config.test
    SOURCES test/ros/c167_bridge_config_rostest.cpp LIBS rover_turn_assist_base_protocol_ros)
  add_dependencies(c167_bridge_config_rostest c167_bridge_node)
endif()
# One bad parameter per node, one FATAL line each: the bridge, the mapper and the customiser.
if(CATKIN_ENABLE_TESTING AND "elevation" IN_LIST RTA_AREAS AND "maneuvers" IN_LIST RTA_AREAS)
  add_rostest(test/ros/node_bad_config.test
    DEPENDENCIES c167_bridge_node elevation_mapper_node ackermann_path_customiser_node)
endif()

# The rostests need rover_sim (cmake/sim.cmake, included after this file; it needs the scip area's
# URG emulator too).
if(CATKIN_ENABLE_TESTING AND "sim" IN_LIST RTA_AREAS AND TARGET rover_turn_assist_urg_emulator)
  rta_add_rostest_gtest(c167_bridge_rostest TEST test/ros/c167_bridge.test SOURCES test/ros/c167_bridge_rostest.cpp
    LIBS rover_turn_assist_base_protocol rover_turn_assist_common)
  add_dependencies(c167_bridge_rostest c167_bridge_node rover_sim)
  rta_add_rostest_gtest(c167_cmd_vel_rostest TEST test/ros/c167_cmd_vel.test SOURCES test/ros/c167_cmd_vel_rostest.cpp
    LIBS rover_turn_assist_base_protocol rover_turn_assist_common)
  add_dependencies(c167_cmd_vel_rostest c167_bridge_node rover_sim)
  rta_add_rostest_gtest(c167_watchdog_rostest TEST test/ros/c167_watchdog.test SOURCES test/ros/c167_watchdog_rostest.cpp
    LIBS rover_turn_assist_base_protocol rover_turn_assist_common)
  add_dependencies(c167_watchdog_rostest c167_bridge_node rover_sim)
  rta_add_rostest_gtest(c167_outage_rostest TEST test/ros/c167_outage.test
    SOURCES test/ros/c167_outage_rostest.cpp
    LIBS rover_turn_assist_base_protocol rover_turn_assist_common)
  add_dependencies(c167_outage_rostest c167_bridge_node rover_sim)
endif()
