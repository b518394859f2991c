# planning: the map loaders (map_server YAML + image, Moving AI .map/.scen) and the planner on what
# they produce.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
rta_fuzz_target(map_loader_fuzz
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/map_loader_fuzz.cpp ${RTA_ROOT}/src/planning/map_io.cpp
          ${RTA_ROOT}/src/planning/cell_decomposition_planner.cpp
  INCLUDES ${OpenCV_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR}
  LIBS opencv_core opencv_imgproc opencv_imgcodecs ${YAML_CPP_LIBRARIES})
