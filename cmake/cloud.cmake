# cloud: per-sweep point clouds from tilted scans, range and mount calibration (issue 4, docs/cloud.md).
rta_core_library(rover_turn_assist_cloud src/cloud/tilt_geometry.cpp src/cloud/scan_projection.cpp
  src/cloud/sweep_assembler.cpp src/cloud/range_calibration.cpp src/cloud/mount_calibration.cpp
  src/cloud/calibration_file.cpp src/cloud/cloud_assembler_config.cpp src/cloud/mount_calibration_node_config.cpp)
target_include_directories(rover_turn_assist_cloud SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS}
  ${YAML_CPP_INCLUDE_DIR})
target_link_libraries(rover_turn_assist_cloud rover_turn_assist_common ${PCL_LIBRARIES} ${YAML_CPP_LIBRARIES})

# ROS layer: the two node classes (tf2, messages, diagnostics).
add_library(rover_turn_assist_cloud_ros src/nodes/cloud_assembler_node.cpp src/nodes/mount_calibration_node.cpp)
rta_ros_target(rover_turn_assist_cloud_ros)
target_link_libraries(rover_turn_assist_cloud_ros rover_turn_assist_cloud rover_turn_assist_node_params rover_turn_assist_ros_io)

add_executable(cloud_assembler_node src/nodes/cloud_assembler_node_main.cpp)
target_link_libraries(cloud_assembler_node rover_turn_assist_cloud_ros)
add_executable(mount_calibration_node src/nodes/mount_calibration_node_main.cpp)
target_link_libraries(mount_calibration_node rover_turn_assist_cloud_ros)
add_executable(range_calibration_tool src/nodes/range_calibration_tool.cpp)
target_link_libraries(range_calibration_tool rover_turn_assist_cloud)
add_executable(bench_cloud bench/bench_cloud.cpp)
rta_source_dir(bench_cloud)
target_compile_options(bench_cloud PRIVATE -O3)
target_include_directories(bench_cloud PRIVATE ${PROJECT_SOURCE_DIR}/test/unit/cloud)
target_link_libraries(bench_cloud rover_turn_assist_cloud_ros)
install(TARGETS rover_turn_assist_cloud_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS cloud_assembler_node mount_calibration_node range_calibration_tool
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/calibrated_urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)

if(CATKIN_ENABLE_TESTING)
  rta_add_gtest(cloud_unit_test SOURCES test/unit/cloud/tilt_geometry_test.cpp
    test/unit/cloud/scan_projection_test.cpp test/unit/cloud/sweep_assembler_test.cpp
    test/unit/cloud/range_calibration_test.cpp test/unit/cloud/mount_calibration_test.cpp
    test/unit/cloud/calibration_file_test.cpp test/unit/cloud/range_calibration_tool_test.cpp
    test/unit/cloud/node_config_test.cpp
    LIBS rover_turn_assist_cloud)
  # range_calibration_tool_test runs the executable.
  add_dependencies(cloud_unit_test range_calibration_tool)
  target_compile_definitions(cloud_unit_test PRIVATE RTA_RANGE_CALIBRATION_TOOL="$<TARGET_FILE:range_calibration_tool>")
  # The ROS layer's projection through a hand-filled tf2::BufferCore: no roscore needed.
  rta_add_gtest(cloud_ros_unit_test SOURCES test/unit/cloud/cloud_tf_test.cpp
    LIBS rover_turn_assist_cloud_ros)
  target_include_directories(cloud_ros_unit_test SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(cloud_ros_unit_test ${urdfdom_LIBRARIES})
  # Scans of the simulated laser (scenes, range errors, noise) when the sim area is built.
  if(TARGET rover_turn_assist_sim)
    rta_add_gtest(cloud_sim_test SOURCES test/unit/cloud/cloud_sim_test.cpp
      LIBS rover_turn_assist_cloud rover_turn_assist_sim)
  endif()
  # End to end with rover_sim and the two drivers (sim, scip and base_protocol areas).
  if(TARGET rover_sim AND TARGET urg_tilt_scan_node AND TARGET c167_bridge_node)
    rta_add_rostest_gtest(cloud_assembler_rostest TEST test/ros/cloud_assembler.test
      SOURCES test/ros/cloud_assembler_rostest.cpp)
    target_include_directories(cloud_assembler_rostest SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIRS})
    add_dependencies(cloud_assembler_rostest rover_sim urg_tilt_scan_node c167_bridge_node cloud_assembler_node)
    add_rostest(test/ros/cloud_assembler_continuous.test DEPENDENCIES cloud_assembler_rostest)
    rta_add_rostest_gtest(calibration_rostest TEST test/ros/calibration_mount.test
      SOURCES test/ros/calibration_rostest.cpp LIBS rover_turn_assist_cloud)
    add_dependencies(calibration_rostest rover_sim urg_tilt_scan_node c167_bridge_node cloud_assembler_node
      mount_calibration_node)
    add_rostest(test/ros/calibration_no_floor.test DEPENDENCIES calibration_rostest)
    rta_add_rostest_gtest(range_calibration_rostest TEST test/ros/range_calibration.test
      SOURCES test/ros/range_calibration_rostest.cpp LIBS rover_turn_assist_common)
    add_dependencies(range_calibration_rostest rover_sim urg_tilt_scan_node)
    roslaunch_add_file_check(launch/calibrate.launch)
  endif()
endif()
