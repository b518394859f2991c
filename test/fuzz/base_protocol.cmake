# base_protocol: the C167 frame parser, payload decoders, odometry and the emulated C167 fed
# arbitrary bytes.
find_package(urdfdom REQUIRED)
rta_fuzz_target(c167_frame_fuzz
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/c167_frame_fuzz.cpp ${RTA_ROOT}/src/base_protocol/frame.cpp
          ${RTA_ROOT}/src/base_protocol/messages.cpp ${RTA_ROOT}/src/base_protocol/odometry.cpp
          ${RTA_ROOT}/src/sim/c167_emulator.cpp ${RTA_ROOT}/src/sim/tilt_servo.cpp
          ${RTA_ROOT}/src/common/vehicle_geometry.cpp
  INCLUDES ${urdfdom_INCLUDE_DIRS}
  LIBS ${urdfdom_LIBRARIES})
