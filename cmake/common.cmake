# common: errors, vehicle geometry from the URDF.
rta_core_library(rover_turn_assist_common src/common/vehicle_geometry.cpp src/common/serial_port.cpp)
target_include_directories(rover_turn_assist_common SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(rover_turn_assist_common ${urdfdom_LIBRARIES} util)
target_compile_definitions(rover_turn_assist_common PUBLIC RTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(CATKIN_ENABLE_TESTING)
  rta_add_gtest(common_unit_test SOURCES test/unit/common/vehicle_geometry_test.cpp test/unit/common/serial_port_test.cpp LIBS rover_turn_assist_common)
endif()
