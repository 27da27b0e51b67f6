<?xml version="1.0"?>
<!-- KUKA LBR iiwa 14 R820, written for manipopt from the published DH parameters
     (d = 0.36, 0, 0.42, 0, 0.4, 0, 0.126): axes z, y, z, -y, z, y, z; tip iiwa_link_ee. -->
<robot name="iiwa14">
  <!-- Collision bodies: spheres and cylinders (read as the capsules around them) fitted by
       manipopt to the iiwa 14 collision meshes of IFL-CAMP/iiwa_stack's iiwa_description
       (meshes/iiwa14/collision/link_0-7.stl); that description's link frames differ from these
       by constant transforms (its kinematics equal ours), applied to the meshes before fitting.
       Every mesh vertex is inside the bodies. docs/collision.md says how to refit. -->
  <link name="iiwa_link_0">
    <collision><origin xyz="-0.020596 -0.004001 0.060330" rpy="-2.466934 1.317252 -2.290567"/><geometry><cylinder radius="0.1344" length="0.0422"/></geometry></collision>
  </link>
  <link name="iiwa_link_1">
    <collision><origin xyz="-0.000035 -0.001333 0.173700" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.0885"/></geometry></collision>
    <collision><origin xyz="-0.000000 -0.026254 0.303782" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0896" length="0.1146"/></geometry></collision>
  </link>
  <link name="iiwa_link_2">
    <collision><origin xyz="-0.000606 0.018690 0.070441" rpy="0.285520 -0.002413 -0.000347"/><geometry><cylinder radius="0.0942" length="0.1503"/></geometry></collision>
  </link>
  <link name="iiwa_link_3">
    <collision><origin xyz="-0.000000 0.005313 0.243834" rpy="-1.570796 0.000000 0.000000"/><geometry><cylinder radius="0.0799" length="0.0081"/></geometry></collision>
    <collision><origin xyz="-0.000000 0.037295 0.379887" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0774" length="0.0824"/></geometry></collision>
  </link>
  <link name="iiwa_link_4">
    <collision><origin xyz="0.000000 -0.036887 0.031234" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0777" length="0.0646"/></geometry></collision>
    <collision><origin xyz="0.000000 -0.010986 0.155344" rpy="-1.570796 0.000000 0.000000"/><geometry><cylinder radius="0.0748" length="0.0207"/></geometry></collision>
  </link>
  <link name="iiwa_link_5">
    <collision><origin xyz="-0.000079 -0.024928 0.223136" rpy="-1.969206 0.002609 -0.003929"/><geometry><cylinder radius="0.0739" length="0.0539"/></geometry></collision>
    <collision><origin xyz="0.000003 -0.064548 0.360315" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0517" length="0.0798"/></geometry></collision>
  </link>
  <link name="iiwa_link_6">
    <collision><origin xyz="-0.000036 -0.005383 0.000459" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.0756" length="0.0630"/></geometry></collision>
  </link>
  <link name="iiwa_link_7">
    <collision><origin xyz="-0.000000 -0.000000 0.087492" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.0524"/></geometry></collision>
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
