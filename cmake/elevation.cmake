# elevation: ROS-free elevation grid, filters, traversability, PCD reader and map files
# (issue 5); the elevation_mapper_node ROS layer and the elevation_map_tool CLI.
include(${CMAKE_CURRENT_LIST_DIR}/elevation_filters.cmake)
rta_core_library(rover_turn_assist_elevation
  src/elevation/param_map.cpp
  src/elevation/elevation_map.cpp
  src/elevation/elevation_grid.cpp
  ${RTA_ELEVATION_FILTER_SOURCES}
  src/elevation/traversability.cpp
  src/elevation/shadow.cpp
  src/elevation/config.cpp
  src/elevation/pcd_reader.cpp
  src/elevation/map_io.cpp
  src/elevation/mapper.cpp
  src/elevation/mapper_node_config.cpp
  src/elevation/knowledge.cpp)
target_include_directories(rover_turn_assist_elevation SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(rover_turn_assist_elevation rover_turn_assist_common yaml-cpp ${OpenCV_LIBS})

add_executable(elevation_map_tool src/nodes/elevation_map_tool.cpp)
target_link_libraries(elevation_map_tool rover_turn_assist_elevation)
install(TARGETS elevation_map_tool RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  set(RTA_ELEVATION_TEST_SOURCES
    test/unit/elevation/elevation_grid_test.cpp
    test/unit/elevation/filters_test.cpp
    test/unit/elevation/traversability_test.cpp
    test/unit/elevation/traversability_areas_test.cpp
    test/unit/elevation/shadow_test.cpp
    test/unit/elevation/gap_fill_test.cpp
    test/unit/elevation/io_test.cpp
    test/unit/elevation/config_test.cpp
    test/unit/elevation/knowledge_test.cpp
    test/unit/elevation/memory_test.cpp
    test/unit/elevation/mapper_node_config_test.cpp)
  rta_add_gtest(elevation_unit_test SOURCES ${RTA_ELEVATION_TEST_SOURCES} LIBS rover_turn_assist_elevation)
  target_include_directories(elevation_unit_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(elevation_unit_test ${PCL_LIBRARIES})
endif()
if(CATKIN_ENABLE_TESTING)
  target_compile_definitions(elevation_unit_test PRIVATE ELEVATION_MAP_TOOL="$<TARGET_FILE:elevation_map_tool>")
  add_dependencies(elevation_unit_test elevation_map_tool)
endif()

# Scene tests need the simulated world (build with RTA_AREAS including sim).
if(CATKIN_ENABLE_TESTING AND TARGET rover_turn_assist_sim)
  rta_add_gtest(elevation_scene_test SOURCES test/unit/elevation/scene_test.cpp test/unit/elevation/coverage_test.cpp
    LIBS rover_turn_assist_elevation rover_turn_assist_sim)
  rta_add_gtest(elevation_shadow_scene_test SOURCES test/unit/elevation/shadow_scene_test.cpp
    LIBS rover_turn_assist_elevation rover_turn_assist_sim)
endif()

# ROS layer.
add_library(rover_turn_assist_elevation_node src/nodes/elevation_mapper_node.cpp)
rta_ros_target(rover_turn_assist_elevation_node)
target_link_libraries(rover_turn_assist_elevation_node rover_turn_assist_elevation rover_turn_assist_node_params
  rover_turn_assist_ros_io)
install(TARGETS rover_turn_assist_elevation_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
add_executable(elevation_mapper_node src/nodes/elevation_mapper_node_main.cpp)
target_link_libraries(elevation_mapper_node rover_turn_assist_elevation_node)
install(TARGETS elevation_mapper_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
if(CATKIN_ENABLE_TESTING)
  rta_add_rostest_gtest(elevation_mapper_rostest TEST test/ros/elevation_mapper.test
    SOURCES test/ros/elevation_mapper_rostest.cpp LIBS rover_turn_assist_elevation)
  add_dependencies(elevation_mapper_rostest elevation_mapper_node)
  # Live tuning through dynamic_reconfigure's Python client.
  add_rostest(test/ros/elevation_reconfigure.test DEPENDENCIES elevation_mapper_node)
endif()

# Benchmark (always optimised); it times the message conversion too, so it links the ROS layer.
add_executable(bench_elevation bench/bench_elevation.cpp)
rta_source_dir(bench_elevation)
target_compile_options(bench_elevation PRIVATE -O3)
target_link_libraries(bench_elevation rover_turn_assist_elevation rover_turn_assist_ros_io)

# The whole pipeline on mars_yard needs the other areas' nodes.
if(CATKIN_ENABLE_TESTING AND TARGET rover_sim AND TARGET cloud_assembler_node AND TARGET urg_tilt_scan_node
   AND TARGET c167_bridge_node AND TARGET rover_turn_assist_sim)
  rta_add_rostest_gtest(elevation_mars_yard_rostest TEST test/ros/elevation_mars_yard.test
    SOURCES test/ros/elevation_mars_yard_rostest.cpp LIBS rover_turn_assist_sim)
  add_dependencies(elevation_mars_yard_rostest elevation_mapper_node rover_sim cloud_assembler_node
    urg_tilt_scan_node c167_bridge_node)
endif()
