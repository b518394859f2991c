# maneuvers: Ackermann path customiser (issue 7): core library, plan_tool, the customiser node, benchmark.
rta_core_library(rover_turn_assist_maneuvers
  src/maneuvers/path.cpp src/maneuvers/vehicle_model.cpp src/maneuvers/footprint_checker.cpp
  src/maneuvers/atomic_maneuvers.cpp src/maneuvers/reeds_shepp.cpp src/maneuvers/maneuver_planner.cpp
  src/maneuvers/plan_report.cpp src/maneuvers/lower_bound.cpp src/maneuvers/pose_pairs.cpp
  src/maneuvers/pose_space_bound.cpp src/maneuvers/refusal.cpp src/maneuvers/customiser_config.cpp
  src/maneuvers/jiang_smooth.cpp)
target_include_directories(rover_turn_assist_maneuvers SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS}
                           ${YAML_CPP_INCLUDE_DIR})
target_link_libraries(rover_turn_assist_maneuvers rover_turn_assist_common ${OMPL_LIBRARIES}
                      opencv_core opencv_imgproc opencv_imgcodecs ${YAML_CPP_LIBRARIES})
# The planner's insides: the context every method gets, the search pieces, one file per method
# (methods/registry.cpp lists them); their private headers sit beside them.
target_sources(rover_turn_assist_maneuvers PRIVATE
  src/maneuvers/planning_context.cpp src/maneuvers/lattice_search.cpp src/maneuvers/shortcut.cpp
  src/maneuvers/cusp_repair.cpp src/maneuvers/methods/registry.cpp src/maneuvers/methods/turn.cpp
  src/maneuvers/methods/shift.cpp src/maneuvers/methods/six_atomic.cpp src/maneuvers/methods/seven_atomic.cpp
  src/maneuvers/methods/smooth.cpp src/maneuvers/methods/lattice.cpp src/maneuvers/methods/reeds_shepp.cpp src/maneuvers/methods/auto.cpp)
target_include_directories(rover_turn_assist_maneuvers PRIVATE ${PROJECT_SOURCE_DIR}/src/maneuvers)

# The customiser node and plan_tool need the holonomic planner (area "planning").
if(TARGET rover_turn_assist_planning)
  add_executable(plan_tool src/nodes/plan_tool_main.cpp src/nodes/plan_tool.cpp)
  target_link_libraries(plan_tool rover_turn_assist_maneuvers rover_turn_assist_planning)
  install(TARGETS plan_tool RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

  add_executable(bench_maneuvers bench/bench_maneuvers.cpp)
  rta_source_dir(bench_maneuvers)
  target_compile_options(bench_maneuvers PRIVATE -O3)
  target_link_libraries(bench_maneuvers rover_turn_assist_maneuvers rover_turn_assist_planning)
  target_compile_definitions(bench_maneuvers PRIVATE RTA_BENCH_MAPS_DIR="${PROJECT_SOURCE_DIR}/test/data/bench_maps")
endif()

add_library(rover_turn_assist_customiser_node src/nodes/ackermann_path_customiser_node.cpp)
rta_ros_target(rover_turn_assist_customiser_node)
target_link_libraries(rover_turn_assist_customiser_node rover_turn_assist_maneuvers rover_turn_assist_node_params
  rover_turn_assist_ros_io)
install(TARGETS rover_turn_assist_customiser_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
add_executable(ackermann_path_customiser_node src/nodes/ackermann_path_customiser_node_main.cpp)
target_link_libraries(ackermann_path_customiser_node rover_turn_assist_customiser_node)
install(TARGETS ackermann_path_customiser_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  rta_add_gtest(maneuvers_unit_test
    SOURCES test/unit/maneuvers/path_test.cpp test/unit/maneuvers/footprint_checker_test.cpp
            test/unit/maneuvers/atomic_maneuvers_test.cpp test/unit/maneuvers/maneuver_planner_test.cpp
            test/unit/maneuvers/lower_bound_test.cpp test/unit/maneuvers/pose_space_bound_test.cpp
            test/unit/maneuvers/refusal_test.cpp test/unit/maneuvers/path_invariants.cpp
            test/unit/maneuvers/jiang_smooth_test.cpp test/unit/maneuvers/customiser_config_test.cpp
    LIBS rover_turn_assist_maneuvers)
  rta_add_rostest_gtest(customiser_rostest TEST test/ros/customiser_node.test SOURCES test/ros/customiser_rostest.cpp)
  if(TARGET cell_decomposition_planner_node)
    # Live tuning through dynamic_reconfigure's Python client, with the real holonomic planner.
    add_rostest(test/ros/customiser_reconfigure.test
      DEPENDENCIES ackermann_path_customiser_node cell_decomposition_planner_node)
  endif()
  if(TARGET rover_turn_assist_planning)
    # With the real holonomic planner: plan_tool's contract and properties on the shared bench maps.
    rta_add_gtest(maneuvers_tool_test
      SOURCES test/unit/maneuvers/plan_tool_test.cpp test/unit/maneuvers/bench_maps_test.cpp
              test/unit/maneuvers/path_invariants.cpp src/nodes/plan_tool.cpp
      LIBS rover_turn_assist_maneuvers rover_turn_assist_planning)
    target_compile_definitions(maneuvers_tool_test PRIVATE RTA_BENCH_MAPS_DIR="${PROJECT_SOURCE_DIR}/test/data/bench_maps")
  endif()
endif()
