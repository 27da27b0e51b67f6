<?xml version="1.0"?>
<!-- Franka Emika Panda arm, written for manipopt from the published modified DH parameters.
     Default tip: panda_link8 (the flange). The hand and its TCP (0.1034 m along z, -pi/4 yaw)
     are rigidly attached to the same body; they hang off panda_link7 beside panda_link8 so that
     the flange stays the nearest leaf and thus the default tip (docs/kinematics.md). The
     fingers are held open: the gripper's prismatic finger joints (0 to 0.04 m each) are written
     as fixed joints at 0.04 m, 8 cm between the fingers, since manipopt plans the arm alone. -->
<robot name="panda">
  <!-- Collision bodies: spheres and cylinders (read as the capsules around them) fitted by
       manipopt to the collision meshes of frankaemika/franka_ros's franka_description
       (meshes/collision/link0-7.stl and hand.stl, and the finger.stl it had before its fingers
       became boxes, each in its link's frame); every mesh vertex is inside them. docs/collision.md says how to refit. -->
  <link name="panda_link0">
    <collision><origin xyz="-0.028866 0.000024 0.036614" rpy="0.012816 1.123514 0.008067"/><geometry><cylinder radius="0.1056" length="0.0635"/></geometry></collision>
  </link>
  <link name="panda_link1">
    <collision><origin xyz="0.000470 -0.026957 -0.072822" rpy="0.327860 -0.004601 -0.000761"/><geometry><cylinder radius="0.0756" length="0.1500"/></geometry></collision>
    <collision><origin xyz="-0.000011 -0.055538 0.006821" rpy="-1.183538 -0.022318 0.015001"/><geometry><cylinder radius="0.0567" length="0.0568"/></geometry></collision>
  </link>
  <link name="panda_link2">
    <collision><origin xyz="-0.001306 -0.076568 0.028474" rpy="-1.282236 0.016919 -0.012626"/><geometry><cylinder radius="0.0753" length="0.1565"/></geometry></collision>
    <collision><origin xyz="0.000294 0.006145 0.054814" rpy="0.357684 -0.037497 -0.006779"/><geometry><cylinder radius="0.0567" length="0.0597"/></geometry></collision>
  </link>
  <link name="panda_link3">
    <collision><origin xyz="0.031693 0.014219 -0.053011" rpy="-0.343949 0.863514 -0.159715"/><geometry><cylinder radius="0.0731" length="0.0868"/></geometry></collision>
    <collision><origin xyz="0.079728 0.045063 -0.006652" rpy="-1.833766 -0.095506 0.124551"/><geometry><cylinder radius="0.0670" length="0.0264"/></geometry></collision>
  </link>
  <link name="panda_link4">
    <collision><origin xyz="-0.041765 0.036166 0.026017" rpy="0.792771 0.744294 0.323880"/><geometry><cylinder radius="0.0833" length="0.1130"/></geometry></collision>
  </link>
  <link name="panda_link5">
    <collision><origin xyz="-0.001190 0.034646 -0.123430" rpy="-0.290348 0.010505 -0.001536"/><geometry><cylinder radius="0.0727" length="0.2020"/></geometry></collision>
    <collision><origin xyz="0.001410 0.066697 -0.004327" rpy="-1.696366 -0.043133 0.048918"/><geometry><cylinder radius="0.0624" length="0.0314"/></geometry></collision>
  </link>
  <link name="panda_link6">
    <collision><origin xyz="0.054033 0.008972 -0.000094" rpy="0.000000 1.570796 0.000000"/><geometry><cylinder radius="0.0748" length="0.0692"/></geometry></collision>
  </link>
  <link name="panda_link7">
    <collision><origin xyz="0.014624 0.014997 0.075098" rpy="-1.522053 0.773825 -0.740340"/><geometry><cylinder radius="0.0494" length="0.0560"/></geometry></collision>
  </link>
  <link name="panda_link8"/>
  <link name="panda_hand">
    <collision><origin xyz="-0.000104 -0.072914 0.022908" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0319" length="0.0498"/></geometry></collision>
    <collision><origin xyz="0.000495 0.011976 0.023520" rpy="-1.528520 0.011303 -0.010835"/><geometry><cylinder radius="0.0474" length="0.1187"/></geometry></collision>
  </link>
  <link name="panda_hand_tcp"/>
  <link name="panda_leftfinger">
    <collision><origin xyz="0.000000 0.014412 0.010724" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0162" length="0.013881"/></geometry></collision>
    <collision><origin xyz="0.000000 0.013981 0.031847" rpy="0.000000 1.570796 0.000000"/><geometry><cylinder radius="0.0052" length="0.016925"/></geometry></collision>
    <collision><origin xyz="0.000000 0.008193 0.042388" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0125" length="0.008892"/></geometry></collision>
  </link>
  <!-- The right finger is the left one turned by pi about z. -->
  <link name="panda_rightfinger">
    <collision><origin xyz="0.000000 -0.014412 0.010724" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0162" length="0.013881"/></geometry></collision>
    <collision><origin xyz="0.000000 -0.013981 0.031847" rpy="0.000000 1.570796 0.000000"/><geometry><cylinder radius="0.0052" length="0.016925"/></geometry></collision>
    <collision><origin xyz="0.000000 -0.008193 0.042388" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0125" length="0.008892"/></geometry></collision>
  </link>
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
  <joint name="panda_finger_joint1" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0.04 0.0584" rpy="0 0 0"/>
  </joint>
  <joint name="panda_finger_joint2" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 -0.04 0.0584" rpy="0 0 0"/>
  </joint>
</robot>
