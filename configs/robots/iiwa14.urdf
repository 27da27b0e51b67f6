<?xml version="1.0"?>
<!-- KUKA LBR iiwa 14 R820, written for manipopt from the published DH parameters
     (d = 0.36, 0, 0.42, 0, 0.4, 0, 0.126): axes z, y, z, -y, z, y, z; tip iiwa_link_ee. -->
<robot name="iiwa14">
  <!-- Collision bodies: approximate housings as cylinders along each link's z (manipopt reads
       them as the capsules around them), sized from the arm's segment lengths. -->
  <link name="iiwa_link_0"/>
  <link name="iiwa_link_1">
    <collision><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><cylinder radius="0.08" length="0.2"/></geometry></collision>
  </link>
  <link name="iiwa_link_2">
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.08" length="0.12"/></geometry></collision>
  </link>
  <link name="iiwa_link_3">
    <collision><origin xyz="0 0 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.2"/></geometry></collision>
  </link>
  <link name="iiwa_link_4">
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.12"/></geometry></collision>
  </link>
  <link name="iiwa_link_5">
    <collision><origin xyz="0 0 0.24" rpy="0 0 0"/><geometry><cylinder radius="0.065" length="0.18"/></geometry></collision>
  </link>
  <link name="iiwa_link_6">
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.06"/></geometry></collision>
  </link>
  <link name="iiwa_link_7">
    <collision><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.05"/></geometry></collision>
  </link>
  <link name="iiwa_link_ee"/>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="iiwa_link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839036" upper="2.96705972839036" velocity="1.48352986419518" effort="320"/>
  </joint>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/>
    <child link="iiwa_link_2"/>
    <origin xyz="0 0 0.36" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023932" upper="2.0943951023932" velocity="1.48352986419518" effort="320"/>
  </joint>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/>
    <child link="iiwa_link_3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839036" upper="2.96705972839036" velocity="1.74532925199433" effort="176"/>
  </joint>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/>
    <child link="iiwa_link_4"/>
    <origin xyz="0 0 0.42" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023932" upper="2.0943951023932" velocity="1.30899693899575" effort="176"/>
  </joint>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/>
    <child link="iiwa_link_5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839036" upper="2.96705972839036" velocity="2.26892802759263" effort="110"/>
  </joint>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/>
    <child link="iiwa_link_6"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023932" upper="2.0943951023932" velocity="2.35619449" effort="40"/>
  </joint>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/>
    <child link="iiwa_link_7"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05432619099008" upper="3.05432619099008" velocity="2.35619449" effort="40"/>
  </joint>
  <joint name="iiwa_joint_ee" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="iiwa_link_ee"/>
    <origin xyz="0 0 0.126" rpy="0 0 0"/>
  </joint>
</robot>
