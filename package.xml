<?xml version="1.0"?>
<package format="2">
  <name>rover_turn_assist</name>
  <version>0.1.0</version>
  <description>
    Teleoperation assistance for tight turns of an Ackermann-steered rover (Outdoor Merlin):
    URG-04LX tilt-scan driver, point-cloud assembly and calibration, elevation mapping and
    filtering, exact-cell-decomposition planning, 7-atomic and smooth Ackermann maneuvers,
    the C167 base bridge and the rover_sim hardware emulator.
  </description>
  <maintainer email="rover-team@outdoor-merlin.org">Outdoor Merlin rover team</maintainer>
  <license>BSD</license>

  <!-- Every dependency is what CMakeLists.txt/cmake/*.cmake, the code, the launch files and the
       installed scripts use (rosdep keys; Debian's names are in scripts/setup). -->
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>message_filters</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>interactive_markers</depend>
  <depend>eigen</depend>
  <depend>urdfdom</depend>
  <depend>libpcl-all-dev</depend>
  <depend>ompl</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <!-- bench_cloud (built with the package) and the cloud unit test project scans with it. -->
  <build_depend>laser_geometry</build_depend>
  <!-- tf_tree.test reads the URDF with urdf::Model; found with the other components. -->
  <build_depend>urdf</build_depend>

  <!-- launch files: robot_state_publisher, tf2_ros' static_transform_publisher (above), rviz,
       rosbag record/play; scripts/calibrated_urdf (installed, run by the launch files). -->
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>libgtest-dev</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>roslib</test_depend>
  <test_depend>genpy</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>urdf</test_depend>
  <test_depend>laser_geometry</test_depend>
</package>
