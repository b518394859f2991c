# common: errors, range checks of the configurations, vehicle geometry from the URDF.
rta_core_library(rover_turn_assist_common src/common/vehicle_geometry.cpp src/common/serial_port.cpp
                 src/common/package_path.cpp src/common/validate.cpp src/common/plan_error.cpp)
target_include_directories(rover_turn_assist_common SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(rover_turn_assist_common ${urdfdom_LIBRARIES} util)

if(CATKIN_ENABLE_TESTING)
  rta_add_gtest(common_unit_test SOURCES test/unit/common/vehicle_geometry_test.cpp test/unit/common/serial_port_test.cpp
                 test/unit/common/package_path_test.cpp test/unit/common/footprint_free_grid_test.cpp
                 test/unit/common/validate_test.cpp LIBS rover_turn_assist_common)
endif()

# The parameter helpers of every node (ROS layer: typed reads, unknown keys, robot_description).
add_library(rover_turn_assist_node_params src/nodes/params.cpp)
rta_ros_target(rover_turn_assist_node_params)
target_link_libraries(rover_turn_assist_node_params rover_turn_assist_common)
install(TARGETS rover_turn_assist_node_params
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
if(CATKIN_ENABLE_TESTING)
  rta_add_rostest_gtest(node_params_rostest TEST test/ros/node_params.test SOURCES test/ros/node_params_rostest.cpp
    LIBS rover_turn_assist_node_params)
endif()
