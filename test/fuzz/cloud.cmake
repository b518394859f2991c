# cloud: the mount calibration file (config/calibration.yaml) and the corrected mount it gives.
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
rta_fuzz_target(calibration_file_fuzz
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/calibration_file_fuzz.cpp ${RTA_ROOT}/src/cloud/calibration_file.cpp
          ${RTA_ROOT}/src/cloud/tilt_geometry.cpp ${RTA_ROOT}/src/common/vehicle_geometry.cpp
  INCLUDES ${YAML_CPP_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS}
  LIBS ${YAML_CPP_LIBRARIES} ${urdfdom_LIBRARIES})
