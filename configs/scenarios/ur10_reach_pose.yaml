# The UR10 reaches a full tip pose: position (0.6, 0.3, 0.5) m and the tool pointing straight
# down (rpy [π, 0, 0]: tool z along −z of the base) in 10 s, from the best of 20 pose IK
# solutions. An SE(3) factor holds position and rotation (the log of the rotation error,
# docs/method.md §7); `end_effector_reached` checks both against the tolerances below. Variants:
# `free_axis: z` keeps only the tool's z axis pointing down (any rotation about it allowed).
description: UR10 reaching a tip pose (position and orientation) from the best of 20 IK solutions
robot:
  urdf: ../robots/ur10.urdf
trajectory:
  duration: 10.0
  support_states: 11
  interpolated_per_interval: 8
  qc: 1.0e5
start:
  position: [0.3, -1.2, 1.0, -1.9, -1.5707963, 0.4]
goal:
  end_effector:
    position: [0.6, 0.3, 0.5]
    rpy: [3.14159265358979, 0, 0]
    tolerance: {position: 0.001, orientation: 0.01}
manipulability:
  covariance: 1.0e-4
limits:
  # The joint-limit hinge is soft: the pose IK solution has wrist 1 near −2π, and without a
  # margin the manipulability pull leaves it 6 mrad past its limit (position_limits unmet).
  margin: 0.05
initialization:
  method: straight_line
  ik_solutions: 20
output:
  dt: 0.01
