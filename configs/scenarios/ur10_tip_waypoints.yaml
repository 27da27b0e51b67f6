# Fig. 3's problem (the UR10 from a near-singular start to a goal configuration in 10 s) with
# the tip required at two Cartesian waypoints on the way: the position (0.45, 0.40, 1.20) m at
# 3 s, and at 7.5 s the full pose the straight line's tip has at 3/4 of the way.
# Each waypoint is an end-effector factor on the interpolated state at its time;
# `waypoints_reached` checks each there, within 1 mm (and 0.01 rad for the pose), and
# report.json's waypoint_errors lists them.
description: UR10 goal-configuration reaching through two timed tip waypoints
robot:
  urdf: ../robots/ur10.urdf
trajectory:
  duration: 10.0
  support_states: 11
  interpolated_per_interval: 8
  qc: 1.0e-3
start:
  position: [0.3, -1.2, 0.001, -1.9, -1.5707963, 0.4]
goal:
  position: [1.0, -1.4, 1.0, -1.2, -1.5707963, 0.5]
manipulability:
  covariance: 1.0e-4
end_effector_waypoints:
  - time: 3.0
    position: [0.45, 0.40, 1.20]
  - time: 7.5
    position: [0.3879, 0.6615, 1.0082]
    orientation: [-0.8028, 0.5615, -0.0271, 0.1988]   # qx, qy, qz, qw
    tolerance: {position: 0.001, orientation: 0.01}
initialization: straight_line
output:
  dt: 0.01
