<?xml version="1.0"?>
<!-- Franka Emika Panda arm, written for manipopt from the published modified DH parameters.
     Default tip: panda_link8 (the flange). The hand and its TCP (0.1034 m along z, -pi/4 yaw)
     are rigidly attached to the same body; they hang off panda_link7 beside panda_link8 so that
     the flange stays the nearest leaf and thus the default tip (docs/kinematics.md). -->
<robot name="panda">
  <!-- Collision bodies: Franka's published self-collision capsules (centre, axis z, radius,
       length, without its 0.03 m padding), written as cylinders, which manipopt reads as the
       capsules around them; the hand's is an approximation along its finger axis. -->
  <link name="panda_link0"/>
  <link name="panda_link1">
    <collision><origin xyz="0 0 -0.1915" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.283"/></geometry></collision>
  </link>
  <link name="panda_link2">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <link name="panda_link3">
    <collision><origin xyz="0 0 -0.145" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.15"/></geometry></collision>
  </link>
  <link name="panda_link4">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <link name="panda_link5">
    <collision><origin xyz="0 0 -0.26" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.1"/></geometry></collision>
    <collision><origin xyz="0 0.08 -0.13" rpy="0 0 0"/><geometry><cylinder radius="0.025" length="0.14"/></geometry></collision>
  </link>
  <link name="panda_link6">
    <collision><origin xyz="0 0 -0.03" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.08"/></geometry></collision>
  </link>
  <link name="panda_link7">
    <collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.14"/></geometry></collision>
  </link>
  <link name="panda_link8"/>
  <link name="panda_hand">
    <collision><origin xyz="0 0 0.04" rpy="1.5707963 0 0"/><geometry><cylinder radius="0.04" length="0.12"/></geometry></collision>
  </link>
  <link name="panda_hand_tcp"/>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/>
    <child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/>
    <child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267949 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/>
    <child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267949 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/>
    <child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267949 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/>
    <child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267949 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/>
    <child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267949 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/>
    <child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267949 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_hand"/>
    <origin xyz="0 0 0.107" rpy="0 0 -0.785398163397448"/>
  </joint>
  <joint name="panda_hand_tcp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_hand_tcp"/>
    <origin xyz="0 0 0.1034" rpy="0 0 0"/>
  </joint>
</robot>
