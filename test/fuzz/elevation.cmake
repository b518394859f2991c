# elevation: the PCD reader fed arbitrary bytes, then the grid and traversability on the points.
find_package(urdfdom REQUIRED)
include(${RTA_ROOT}/cmake/elevation_filters.cmake)
# What every elevation target runs: grid, map, filter chain and traversability on the rover's URDF.
set(RTA_FUZZ_ELEVATION_CORE
    ${RTA_ROOT}/src/elevation/elevation_grid.cpp ${RTA_ROOT}/src/elevation/elevation_map.cpp
    ${RTA_ROOT}/src/elevation/traversability.cpp ${RTA_ELEVATION_FILTER_SOURCES}
    ${RTA_ROOT}/src/elevation/param_map.cpp
    ${RTA_ROOT}/src/elevation/shadow.cpp ${RTA_ROOT}/src/elevation/knowledge.cpp
    ${RTA_ROOT}/src/common/vehicle_geometry.cpp ${RTA_ROOT}/src/common/validate.cpp)
rta_fuzz_target(elevation_pcd_fuzz
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/elevation_pcd_fuzz.cpp ${RTA_ROOT}/src/elevation/pcd_reader.cpp
          ${RTA_FUZZ_ELEVATION_CORE}
  INCLUDES ${urdfdom_INCLUDE_DIRS}
  LIBS ${urdfdom_LIBRARIES})
# elevation: the YAML loaders. Filter-chain files (config/elevation_filters.yaml) through the
# chain onto a small map; the elevation_mapper section of a vehicle file through the grid and
# traversability.
find_package(yaml-cpp REQUIRED)
rta_fuzz_target(elevation_filter_chain_fuzz
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/elevation_filter_chain_fuzz.cpp ${RTA_ROOT}/src/elevation/config.cpp
          ${RTA_FUZZ_ELEVATION_CORE}
  INCLUDES ${YAML_CPP_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS}
  LIBS ${YAML_CPP_LIBRARIES} ${urdfdom_LIBRARIES})
rta_fuzz_target(elevation_mapper_config_fuzz
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/elevation_mapper_config_fuzz.cpp ${RTA_ROOT}/src/elevation/config.cpp
          ${RTA_FUZZ_ELEVATION_CORE}
  INCLUDES ${YAML_CPP_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS}
  LIBS ${YAML_CPP_LIBRARIES} ${urdfdom_LIBRARIES})
