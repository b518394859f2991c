# sim: the simulated world (scenes, ray casting, laser model) and the rover_sim executable.
rta_core_library(rover_turn_assist_sim src/sim/scene.cpp src/sim/world.cpp src/sim/laser_model.cpp
  src/sim/rover_sim_options.cpp)
target_include_directories(rover_turn_assist_sim SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS}
  ${YAML_CPP_INCLUDE_DIR})
target_link_libraries(rover_turn_assist_sim rover_turn_assist_common ${OpenCV_LIBS} ${YAML_CPP_LIBRARIES})

# rover_sim drives the two emulators; their libraries come from the scip and base_protocol areas.
# A build of fewer areas (e.g. RTA_AREAS="common;sim;cloud" for scene tests) still gets the world
# library above, without rover_sim and its tests.
if(TARGET rover_turn_assist_urg_emulator AND TARGET rover_turn_assist_c167_emulator)
  rta_core_library(rover_turn_assist_rover_sim src/sim/rover_sim.cpp)
  target_link_libraries(rover_turn_assist_rover_sim rover_turn_assist_sim rover_turn_assist_urg_emulator
    rover_turn_assist_c167_emulator)
  add_executable(rover_sim src/sim/rover_sim_main.cpp)
  target_link_libraries(rover_sim rover_turn_assist_rover_sim)
  install(TARGETS rover_sim RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  if(CATKIN_ENABLE_TESTING)
    # End to end through the ptys with the real host drivers of the scip and base_protocol areas.
    rta_add_gtest(rover_sim_test SOURCES test/unit/sim/rover_sim_test.cpp
      LIBS rover_turn_assist_rover_sim rover_turn_assist_scip rover_turn_assist_base_protocol)
    # rover_sim + robot_state_publisher: the URDF's tf tree and the two ptys.
    rta_add_rostest_gtest(tf_tree_rostest TEST test/ros/tf_tree.test SOURCES test/ros/tf_tree_rostest.cpp)
    target_include_directories(tf_tree_rostest SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIRS})
    add_dependencies(tf_tree_rostest rover_sim)
    # The emulated tilt servo's limits (built with the C167 emulator).
    rta_add_gtest(tilt_servo_test SOURCES test/unit/sim/tilt_servo_test.cpp LIBS rover_turn_assist_c167_emulator)
  endif()
endif()

if(CATKIN_ENABLE_TESTING)
  rta_add_gtest(sim_unit_test SOURCES test/unit/sim/scene_test.cpp test/unit/sim/world_test.cpp
    test/unit/sim/laser_model_test.cpp test/unit/sim/rover_sim_options_test.cpp LIBS rover_turn_assist_sim)
endif()
