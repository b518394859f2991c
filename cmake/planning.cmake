# planning: exact cell decomposition planner (issue 6), map loaders, the planner node, benchmark.
rta_core_library(rover_turn_assist_planning src/planning/cell_decomposition_planner.cpp src/planning/map_io.cpp
  src/planning/planner_node_config.cpp)
target_include_directories(rover_turn_assist_planning SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR})
target_link_libraries(rover_turn_assist_planning rover_turn_assist_common opencv_core opencv_imgproc opencv_imgcodecs ${YAML_CPP_LIBRARIES})

add_library(rover_turn_assist_planner_node src/nodes/cell_decomposition_planner_node.cpp)
rta_ros_target(rover_turn_assist_planner_node)
target_link_libraries(rover_turn_assist_planner_node rover_turn_assist_planning rover_turn_assist_common rover_turn_assist_node_params
  rover_turn_assist_ros_io)

add_executable(cell_decomposition_planner_node src/nodes/cell_decomposition_planner_node_main.cpp)
target_link_libraries(cell_decomposition_planner_node rover_turn_assist_planner_node)
install(TARGETS rover_turn_assist_planner_node ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS cell_decomposition_planner_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Benchmarks always run optimised, whatever the workspace's build type.
add_executable(bench_planning bench/bench_planning.cpp)
target_compile_options(bench_planning PRIVATE -O3)
target_include_directories(bench_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(bench_planning rover_turn_assist_planning ${OMPL_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  rta_add_gtest(planning_unit_test
    SOURCES test/unit/planning/cell_decomposition_planner_test.cpp test/unit/planning/completeness_test.cpp
            test/unit/planning/map_io_test.cpp test/unit/planning/planner_node_config_test.cpp
    LIBS rover_turn_assist_planning)
  target_compile_definitions(planning_unit_test PRIVATE RTA_BENCH_MAPS_DIR="${PROJECT_SOURCE_DIR}/test/data/bench_maps")
  rta_add_rostest_gtest(planner_rostest TEST test/ros/planner_service.test SOURCES test/ros/planner_rostest.cpp)
  add_rostest(test/ros/planner_bad_config.test)
endif()
