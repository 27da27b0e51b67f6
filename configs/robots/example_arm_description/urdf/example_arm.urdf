<?xml version="1.0"?>
<!-- A 4-joint example arm whose collision geometry is meshes, as a manufacturer's description
     has it: package:// URIs (found through ROS_PACKAGE_PATH, AMENT_PREFIX_PATH or
     robot.package_paths) and one path relative to this file. Meshes: scripts/make_example_arm.py. -->
<robot name="example_arm">
  <link name="base_link">
    <collision><geometry><mesh filename="package://example_arm_description/meshes/base.stl"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <collision><geometry><mesh filename="package://example_arm_description/meshes/shoulder.stl"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <collision><geometry><mesh filename="package://example_arm_description/meshes/upper_arm.stl"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <collision><geometry><mesh filename="../meshes/forearm.obj"/></geometry></collision>
  </link>
  <link name="wrist_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://example_arm_description/meshes/wrist.stl" scale="1 1 1"/></geometry></collision>
  </link>
  <link name="tool0"/>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" velocity="2.0" effort="100"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" velocity="2.0" effort="100"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0.45 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" velocity="2.0" effort="100"/>
  </joint>
  <joint name="wrist_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3.14159" upper="3.14159" velocity="2.0" effort="100"/>
  </joint>
  <joint name="tool0_joint" type="fixed">
    <parent link="wrist_link"/><child link="tool0"/><origin xyz="0.08 0 0" rpy="0 0 0"/>
  </joint>
</robot>
