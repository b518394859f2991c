cmake_minimum_required(VERSION 3.16)
project(rover_turn_assist)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra -Wpedantic)

# make test SANITIZE=address,undefined builds everything instrumented.
set(RTA_SANITIZE "" CACHE STRING "comma-separated -fsanitize= list (empty: none)")
if(RTA_SANITIZE)
  add_compile_options(-fsanitize=${RTA_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${RTA_SANITIZE})
  # Under ASan Eigen switches to its offset ("handmade") aligned allocator, while Debian's
  # uninstrumented PCL frees Eigen-allocated clouds with plain free() (bad-free in
  # mount_calibration_node). glibc's and ASan's malloc are 16-byte aligned: keep Eigen on malloc.
  if(RTA_SANITIZE MATCHES "address")
    add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
endif()

set(RTA_CATKIN_COMPONENTS
  roscpp std_msgs std_srvs geometry_msgs sensor_msgs nav_msgs visualization_msgs diagnostic_msgs
  diagnostic_updater actionlib actionlib_msgs tf2 tf2_ros tf2_eigen tf2_geometry_msgs
  laser_geometry interactive_markers message_filters urdf message_generation dynamic_reconfigure)
find_package(catkin REQUIRED COMPONENTS ${RTA_CATKIN_COMPONENTS})
find_package(Eigen3 REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io sample_consensus segmentation filters)
find_package(ompl REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)

# Every definition in msg/, srv/ and action/ is generated (areas add their own files).
file(GLOB RTA_MSGS RELATIVE ${PROJECT_SOURCE_DIR}/msg ${PROJECT_SOURCE_DIR}/msg/*.msg)
file(GLOB RTA_SRVS RELATIVE ${PROJECT_SOURCE_DIR}/srv ${PROJECT_SOURCE_DIR}/srv/*.srv)
file(GLOB RTA_ACTIONS RELATIVE ${PROJECT_SOURCE_DIR}/action ${PROJECT_SOURCE_DIR}/action/*.action)
add_message_files(FILES ${RTA_MSGS})
add_service_files(FILES ${RTA_SRVS})
add_action_files(FILES ${RTA_ACTIONS})
generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs actionlib_msgs)
# Live tuning (cfg/*.cfg -> <Name>Config.h and the Python client's module).
generate_dynamic_reconfigure_options(cfg/ElevationMapper.cfg cfg/Customiser.cfg)

catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS message_runtime roscpp std_msgs std_srvs geometry_msgs sensor_msgs nav_msgs
    visualization_msgs diagnostic_msgs actionlib actionlib_msgs dynamic_reconfigure)

# Every area adds its ROS-free core library, its ROS layer, executables and tests in its own
# fragment, so the areas stay independent. Core libraries use rta_core_library() and never see
# catkin's include directories; ROS targets use rta_ros_target().
function(rta_core_library name)
  add_library(${name} ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  install(TARGETS ${name} ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
          LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
endfunction()

# Tests and benchmarks read the source tree (test/data, config); installed programs find their
# files through ROS_PACKAGE_PATH (common/package_path.h), never through a compiled-in path.
function(rta_source_dir name)
  target_compile_definitions(${name} PRIVATE RTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

function(rta_ros_target name)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_include_directories(${name} SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
  target_link_libraries(${name} ${catkin_LIBRARIES})
  add_dependencies(${name} ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
endfunction()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
endif()

# rta_add_gtest(name SOURCES a.cpp ... LIBS lib ...): a gtest with gtest's own main.
function(rta_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  catkin_add_gtest(${name} ${ARG_SOURCES})
  target_link_libraries(${name} ${ARG_LIBS} gtest_main pthread)
  rta_source_dir(${name})
endfunction()

# rta_add_rostest_gtest(name TEST file.test SOURCES a.cpp ... LIBS lib ...): a gtest node run by rostest.
function(rta_add_rostest_gtest name)
  cmake_parse_arguments(ARG "" "TEST" "SOURCES;LIBS" ${ARGN})
  add_rostest_gtest(${name} ${ARG_TEST} ${ARG_SOURCES})
  rta_ros_target(${name})
  target_link_libraries(${name} ${ARG_LIBS} gtest_main pthread)
  rta_source_dir(${name})
endfunction()

# RTA_AREAS restricts the build to some areas (and what they need), e.g. -DRTA_AREAS="common;scip".
set(RTA_ALL_AREAS common scip base_protocol sim cloud elevation planning maneuvers teleop)
set(RTA_AREAS "${RTA_ALL_AREAS}" CACHE STRING "areas to build")
foreach(area ${RTA_ALL_AREAS})
  if(area IN_LIST RTA_AREAS)
    include(${PROJECT_SOURCE_DIR}/cmake/${area}.cmake OPTIONAL)
  endif()
endforeach()
# The conversion layer of the areas above (their node targets link it).
include(${PROJECT_SOURCE_DIR}/cmake/ros_io.cmake)

install(DIRECTORY launch config urdf rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
