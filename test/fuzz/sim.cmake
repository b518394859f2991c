# sim: scene files (YAML) through the parser, the world and the laser model.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
rta_fuzz_target(scene_fuzz
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/scene_fuzz.cpp ${RTA_ROOT}/src/sim/scene.cpp ${RTA_ROOT}/src/sim/world.cpp
          ${RTA_ROOT}/src/sim/laser_model.cpp ${RTA_ROOT}/src/common/vehicle_geometry.cpp
          ${RTA_ROOT}/src/common/validate.cpp
          ${RTA_ROOT}/src/common/package_path.cpp
  INCLUDES ${OpenCV_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS}
  LIBS opencv_core opencv_imgcodecs ${YAML_CPP_LIBRARIES} ${urdfdom_LIBRARIES})
