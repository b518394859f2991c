# ros_io: every message <-> core conversion of the ROS layer, one file per message family, built
# for the areas present. May include messages, never a node.
set(RTA_ROS_IO_SOURCES src/ros_io/geometry.cpp src/ros_io/occupancy_grid.cpp)
set(RTA_ROS_IO_LIBS rover_turn_assist_common)
set(RTA_ROS_IO_TESTS test/unit/ros_io/geometry_test.cpp test/unit/ros_io/occupancy_grid_test.cpp)
# rta_ros_io_part(area name core_library): src/ros_io/<name>.cpp and its test, if the area is built.
macro(rta_ros_io_part area name library)
  if("${area}" IN_LIST RTA_AREAS)
    list(APPEND RTA_ROS_IO_SOURCES src/ros_io/${name}.cpp)
    list(APPEND RTA_ROS_IO_LIBS ${library})
    list(APPEND RTA_ROS_IO_TESTS test/unit/ros_io/${name}_test.cpp)
  endif()
endmacro()
rta_ros_io_part(base_protocol maneuver rover_turn_assist_base_protocol)
rta_ros_io_part(cloud laser_scan rover_turn_assist_cloud)
rta_ros_io_part(maneuvers maneuver_path rover_turn_assist_maneuvers)
rta_ros_io_part(elevation elevation rover_turn_assist_elevation)

add_library(rover_turn_assist_ros_io ${RTA_ROS_IO_SOURCES})
rta_ros_target(rover_turn_assist_ros_io)
target_link_libraries(rover_turn_assist_ros_io ${RTA_ROS_IO_LIBS})
install(TARGETS rover_turn_assist_ros_io
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Links roscpp's message types but needs no master.
  rta_add_gtest(ros_io_unit_test SOURCES ${RTA_ROS_IO_TESTS} LIBS rover_turn_assist_ros_io)
  rta_ros_target(ros_io_unit_test)
endif()
