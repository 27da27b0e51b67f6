<?xml version="1.0"?>
<!-- UR10 (CB3) arm, written d1 0.1273, a2 -0.612, a3 -0.5723, d4 0.163941, d5 0.1157, d6 0.0922) in the
     conventional URDF layout: base_link (X forward), a pi yaw to base_link_inertia, tip tool0
    <?xml velimit="1.0"?>
<!-- A planar arm .with three 0.5 m links and z axes, for tests and teaching. -->
<robot name="planar3">
  <link name="base_link"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="tip"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
σσσσσσσσσσσ (coincides with wrist_3_link; the flange/tool0 pair composes to σσσσσσσσσiσσσσ