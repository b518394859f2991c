# maneuvers: the customiser section of a vehicle file (config/outdoor_merlin.yaml) and the model
# built from it.
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
rta_fuzz_target(vehicle_limits_fuzz
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/vehicle_limits_fuzz.cpp ${RTA_ROOT}/src/maneuvers/vehicle_model.cpp
          ${RTA_ROOT}/src/common/vehicle_geometry.cpp ${RTA_ROOT}/src/common/validate.cpp
  INCLUDES ${YAML_CPP_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS}
  LIBS ${YAML_CPP_LIBRARIES} ${urdfdom_LIBRARIES})
