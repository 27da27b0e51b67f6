<?xml version="1.0"?>
<package format="3">
  <name>example_arm_description</name>
  <version>0.1.0</version>
  <description>A 4-joint example arm with collision meshes, made by manipopt for its tests and the
    "bring your own robot" guide (docs/own_robot.md).</description>
  <maintainer email="manipopt@example.org">manipopt</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
</package>
