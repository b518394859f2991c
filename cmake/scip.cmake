# scip: URG-04LX SCIP 2.0 driver (codec, framer, device, clock model), its emulator, the tilt-scan
# node, tests and benchmark. See docs/scip.md.
rta_core_library(rover_turn_assist_scip
  src/scip/codec.cpp src/scip/line_framer.cpp src/scip/types.cpp src/scip/range_mapping.cpp
  src/scip/clock_offset.cpp src/scip/device.cpp src/scip/tilt_scan_config.cpp)
target_link_libraries(rover_turn_assist_scip rover_turn_assist_common)

# The emulator is a sim component (rover_sim links it) but speaks SCIP, so it lives with the codec.
rta_core_library(rover_turn_assist_urg_emulator src/sim/urg_emulator.cpp)
target_link_libraries(rover_turn_assist_urg_emulator rover_turn_assist_scip)

add_library(rover_turn_assist_urg_tilt_scan_node src/nodes/urg_tilt_scan_node.cpp)
rta_ros_target(rover_turn_assist_urg_tilt_scan_node)
target_link_libraries(rover_turn_assist_urg_tilt_scan_node rover_turn_assist_scip rover_turn_assist_common rover_turn_assist_node_params)
add_executable(urg_tilt_scan_node src/nodes/urg_tilt_scan_node_main.cpp)
rta_ros_target(urg_tilt_scan_node)
target_link_libraries(urg_tilt_scan_node rover_turn_assist_urg_tilt_scan_node)
install(TARGETS rover_turn_assist_urg_tilt_scan_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS urg_tilt_scan_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Benchmark (scripts/bench runs it from a Release build).
add_executable(bench_scip bench/bench_scip.cpp)
target_link_libraries(bench_scip rover_turn_assist_scip rover_turn_assist_urg_emulator pthread)
set_target_properties(bench_scip PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  rta_add_gtest(scip_unit_test
    SOURCES test/unit/scip/codec_test.cpp test/unit/scip/line_framer_test.cpp
      test/unit/scip/range_mapping_test.cpp test/unit/scip/clock_offset_test.cpp
      test/unit/scip/urg_emulator_test.cpp test/unit/scip/device_test.cpp test/unit/scip/device_pty_test.cpp
      test/unit/scip/tilt_scan_config_test.cpp
    LIBS rover_turn_assist_scip rover_turn_assist_urg_emulator)

  add_dependencies(tests urg_tilt_scan_node)
  # The rostests run the node against rover_sim (and c167_bridge_node for the sweep) when those are
  # built; otherwise against two fixtures, so the scip area can be tested on its own: the emulator
  # on a pty with rover_sim's URG options, and a stand-in for the tilt servo.
  if("sim" IN_LIST RTA_AREAS AND "base_protocol" IN_LIST RTA_AREAS)
    set(urg_rostests sim_streaming sim_checksum sim_faults sim_unplug sim_tilt_sweep)
  else()
    set(urg_rostests streaming checksum faults unplug tilt_sweep)
    add_executable(urg_emulator_fixture test/ros/urg_emulator_fixture.cpp)
    target_link_libraries(urg_emulator_fixture rover_turn_assist_urg_emulator rover_turn_assist_common)
    add_executable(urg_tilt_fixture_node test/ros/urg_tilt_fixture_node.cpp)
    rta_ros_target(urg_tilt_fixture_node)
    foreach(fixture urg_emulator_fixture urg_tilt_fixture_node)
      set_target_properties(${fixture} PROPERTIES
        RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
      add_dependencies(tests ${fixture})
    endforeach()
  endif()
  foreach(case ${urg_rostests})
    rta_add_rostest_gtest(urg_${case}_rostest TEST test/ros/urg_${case}.test SOURCES test/ros/urg_rostest.cpp)
  endforeach()
  if("sim" IN_LIST RTA_AREAS AND "base_protocol" IN_LIST RTA_AREAS)
    rta_add_rostest_gtest(urg_sim_sweep_action_rostest TEST test/ros/urg_sim_sweep_action.test
      SOURCES test/ros/urg_sweep_action_rostest.cpp)
  endif()
  add_rostest(test/ros/urg_bad_config.test)
endif()
