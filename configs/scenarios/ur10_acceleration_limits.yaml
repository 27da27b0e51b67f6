# Fig. 3's problem (the UR10 leaves a near-singular start for a goal configuration in 10 s) with
# every joint's acceleration limited to 2 rad/s². Unlimited, the optimum peaks at 8.8 rad/s²
# (report.json's max_joint_acceleration); limited, at 2.0 with m avg 0.257 (unlimited 0.329,
# the straight line 0.109). One hinge per interval bounds θ̈ at both of its ends, where the GP's
# Hermite acceleration has its extremes, so the limit holds on the continuous trajectory;
# `acceleration_limits` checks it there, and retiming stretches time by √(overshoot) for what
# the soft hinges leave over (here by 0.6 %; docs/method.md §12).
description: UR10 goal-configuration reaching with acceleration limits of 2 rad/s²
robot:
  urdf: ../robots/ur10.urdf
trajectory:
  duration: 10.0
  support_states: 11
  interpolated_per_interval: 8
  qc: 1.0e-3
start:
  position: [0.3, -1.2, 0.001, -1.9, -1.5707963, 0.4]
  covariance: 1.0e-3
goal:
  position: [1.0, -1.4, 1.0, -1.2, -1.5707963, 0.5]
  covariance: 1.0e-3
manipulability:
  covariance: 1.0e-4
limits:
  max_acceleration: 2.0   # rad/s², every joint (or a list of 6)
initialization: straight_line
output:
  dt: 0.01
