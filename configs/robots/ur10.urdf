<?xml version="1.0"?>
<!-- UR10 (CB3) arm, written for manipopt from the published DH parameters
     (d1 0.1273, a2 -0.612, a3 -0.5723, d4 0.163941, d5 0.1157, d6 0.0922) in the
     conventional URDF layout: base_link (X forward), a pi yaw to base_link_inertia, tip tool0
     (coincides with wrist_3_link; the flange/tool0 pair composes to identity). -->
<robot name="ur10">
  <!-- Collision bodies: spheres and cylinders (read as the capsules around them) fitted by
       manipopt to the UR10 collision meshes of ros-industrial/universal_robot's ur_description
       (meshes/ur10/collision/*.stl, with that description's mesh origins); every mesh vertex is
       inside them. docs/collision.md says how to refit. -->
  <link name="base_link"/>
  <link name="base_link_inertia">
    <collision><origin xyz="0.009143 -0.030992 0.019061" rpy="0.000000 1.570796 0.000000"/><geometry><cylinder radius="0.0486" length="0.1147"/></geometry></collision>
    <collision><origin xyz="-0.056212 0.039183 0.019000" rpy="-1.570796 0.000000 0.000000"/><geometry><cylinder radius="0.0275" length="0.0579"/></geometry></collision>
    <collision><origin xyz="-0.009544 0.042526 0.019000" rpy="-1.570796 0.000000 0.000000"/><geometry><cylinder radius="0.0346" length="0.0601"/></geometry></collision>
    <collision><origin xyz="0.046459 0.044173 0.019000" rpy="-1.570796 0.000000 0.000000"/><geometry><cylinder radius="0.0346" length="0.0566"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <collision><origin xyz="0.000450 -0.015375 -0.006500" rpy="0.249121 -0.045279 -0.005670"/><geometry><cylinder radius="0.1049" length="0.0437"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <collision><origin xyz="-0.603506 -0.000682 0.174066" rpy="0.000000 1.570796 0.000000"/><geometry><cylinder radius="0.0822" length="0.0193"/></geometry></collision>
    <collision><origin xyz="-0.323311 -0.000000 0.175941" rpy="0.000000 1.570796 0.000000"/><geometry><cylinder radius="0.0550" length="0.4022"/></geometry></collision>
    <collision><origin xyz="-0.010018 -0.000581 0.169019" rpy="0.000000 1.570796 0.000000"/><geometry><cylinder radius="0.1122" length="0.0178"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <collision><origin xyz="-0.370938 -0.000188 0.054081" rpy="0.000000 1.570796 0.000000"/><geometry><cylinder radius="0.0716" length="0.4161"/></geometry></collision>
    <collision><origin xyz="-0.020052 0.000282 0.052682" rpy="0.076977 1.486400 0.070745"/><geometry><cylinder radius="0.0853" length="0.0383"/></geometry></collision>
  </link>
  <link name="wrist_1_link">
    <collision><origin xyz="0.000000 -0.006469 -0.004020" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0716" length="0.0083"/></geometry></collision>
  </link>
  <link name="wrist_2_link">
    <collision><origin xyz="0.000146 0.006027 -0.003706" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0718" length="0.0077"/></geometry></collision>
  </link>
  <link name="wrist_3_link">
    <collision><origin xyz="-0.000003 -0.001001 -0.022100" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.0460"/></geometry></collision>
  </link>
  <link name="flange"/>
  <link name="tool0"/>
  <joint name="base_link-base_link_inertia" type="fixed">
    <parent link="base_link"/>
    <child link="base_link_inertia"/>
    <origin xyz="0 0 0" rpy="0 0 3.14159265358979"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link_inertia"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1273" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530717959" upper="6.28318530717959" velocity="2.0943951023932" effort="330"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267949 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530717959" upper="6.28318530717959" velocity="2.0943951023932" effort="330"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.612 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530717959" upper="6.28318530717959" velocity="3.14159265358979" effort="150"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.5723 0 0.163941" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530717959" upper="6.28318530717959" velocity="3.14159265358979" effort="56"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 -0.1157 0" rpy="1.5707963267949 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530717959" upper="6.28318530717959" velocity="3.14159265358979" effort="56"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0.0922 0" rpy="1.5707963267949 3.14159265358979 3.14159265358979"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28318530717959" upper="6.28318530717959" velocity="3.14159265358979" effort="56"/>
  </joint>
  <joint name="wrist_3-flange" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267949 -1.5707963267949"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
  </joint>
</robot>
