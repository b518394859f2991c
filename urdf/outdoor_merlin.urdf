<?xml version="1.0"?>
<!--
  Outdoor Merlin rover: the single source of the rover's geometry (every node and tool reads it
  with urdfdom; no dimension is repeated anywhere else).

  PLACEHOLDER DIMENSIONS: wheelbase 0.40 m, track 0.36 m, chassis 0.62 m x 0.44 m, maximum
  steering 0.45 rad, laser about 0.45 m ahead of base_link and 0.35 m up, tilt -40 deg to +10 deg.
  Replace them with measured values of the real rover; nothing else needs to change.

  Frames (REP-103/105): base_link is the rear-axle midpoint on the ground, x forward, y left, z up.
  The chassis box is the footprint used for collision checking. tilt_joint turns the laser (on
  its bracket tilt_link) about its y axis; its axis is -y so that a positive tilt angle pitches the
  laser up and the -40 deg limit looks down at the terrain in front of the rover.
-->
<robot name="outdoor_merlin">
  <material name="body"><color rgba="0.75 0.45 0.15 1"/></material>
  <material name="tyre"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="sensor"><color rgba="0.2 0.2 0.25 1"/></material>

  <link name="base_link"/>

  <link name="chassis">
    <visual>
      <geometry><box size="0.62 0.44 0.18"/></geometry>
      <material name="body"/>
    </visual>
    <collision><geometry><box size="0.62 0.44 0.18"/></geometry></collision>
    <inertial>
      <mass value="12.0"/>
      <inertia ixx="0.23" ixy="0" ixz="0" iyy="0.42" iyz="0" izz="0.58"/>
    </inertial>
  </link>
  <!-- chassis spans x = -0.11 .. 0.51 m, y = -0.22 .. 0.22 m, z = 0.10 .. 0.28 m -->
  <joint name="chassis_joint" type="fixed">
    <parent link="base_link"/>
    <child link="chassis"/>
    <origin xyz="0.20 0 0.19" rpy="0 0 0"/>
  </joint>

  <!-- rear wheels on the rear axle (x = 0) -->
  <link name="rear_left_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.075" length="0.06"/></geometry><material name="tyre"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.075" length="0.06"/></geometry></collision>
  </link>
  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_left_wheel"/>
    <origin xyz="0 0.18 0.075"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rear_right_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.075" length="0.06"/></geometry><material name="tyre"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.075" length="0.06"/></geometry></collision>
  </link>
  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_right_wheel"/>
    <origin xyz="0 -0.18 0.075"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- front wheels: steering knuckle (revolute about z, limits = maximum steering) + wheel -->
  <link name="front_left_steering_link"/>
  <joint name="front_left_steering_joint" type="revolute">
    <parent link="base_link"/>
    <child link="front_left_steering_link"/>
    <origin xyz="0.40 0.18 0.075"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.45" upper="0.45" effort="5" velocity="1.0"/>
  </joint>
  <link name="front_left_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.075" length="0.06"/></geometry><material name="tyre"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.075" length="0.06"/></geometry></collision>
  </link>
  <joint name="front_left_wheel_joint" type="continuous">
    <parent link="front_left_steering_link"/>
    <child link="front_left_wheel"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="front_right_steering_link"/>
  <joint name="front_right_steering_joint" type="revolute">
    <parent link="base_link"/>
    <child link="front_right_steering_link"/>
    <origin xyz="0.40 -0.18 0.075"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.45" upper="0.45" effort="5" velocity="1.0"/>
  </joint>
  <link name="front_right_wheel">
    <visual><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.075" length="0.06"/></geometry><material name="tyre"/></visual>
    <collision><origin rpy="1.5708 0 0"/><geometry><cylinder radius="0.075" length="0.06"/></geometry></collision>
  </link>
  <joint name="front_right_wheel_joint" type="continuous">
    <parent link="front_right_steering_link"/>
    <child link="front_right_wheel"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- tilting unit: servo housing fixed to the chassis; tilt_joint turns the bracket tilt_link,
       which carries the laser (thesis Fig. 3.2: O2 = tilt_joint's frame, O1 = laser) -->
  <link name="tilt_base">
    <visual><origin xyz="0 0 -0.03"/><geometry><box size="0.04 0.06 0.04"/></geometry><material name="sensor"/></visual>
  </link>
  <joint name="tilt_base_joint" type="fixed">
    <parent link="base_link"/>
    <child link="tilt_base"/>
    <origin xyz="0.45 0 0.35" rpy="0 0 0"/>
  </joint>
  <link name="tilt_link"/>
  <joint name="tilt_joint" type="revolute">
    <parent link="tilt_base"/>
    <child link="tilt_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.6981317" upper="0.1745329" effort="2" velocity="1.5"/>
  </joint>
  <link name="laser">
    <visual><geometry><box size="0.05 0.05 0.07"/></geometry><material name="sensor"/></visual>
    <collision><geometry><box size="0.05 0.05 0.07"/></geometry></collision>
  </link>
  <!-- The laser on the bracket: xyz is the thesis' offset [a, b, c] of the sensor from the servo
       axis, rpy its misalignment relative to the axis (thesis 3.3.3), identity here. The mount
       calibration's correction is composed into this origin by scripts/calibrated_urdf. -->
  <joint name="laser_mount_joint" type="fixed">
    <parent link="tilt_link"/>
    <child link="laser"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
