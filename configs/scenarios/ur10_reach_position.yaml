# Reaching an end-effector position (the paper's Sec. V-C): the UR10 moves its tip to a target
# position and stops there. The goal configuration is chosen among 20 inverse-kinematics
# solutions: the one whose straight line from the start keeps the highest minimum
# manipulability (docs/method.md §8); the optimiser then keeps the tip on the target (σ = 0.1 mm)
# with the goal configuration as a soft prior and the final velocity held at zero.
description: UR10 reaching a tip position from the best of 20 IK solutions
robot:
  urdf: ../robots/ur10.urdf
trajectory:
  duration: 10.0
  support_states: 11
  interpolated_per_interval: 8
  qc: 1.0e5
start:
  position: [0.3, -1.2, 1.0, -1.9, -1.5707963, 0.4]
  velocity: [0, 0, 0, 0, 0, 0]
  covariance: 1.0e-3
goal:
  end_effector: [0.5, 0.6, 0.4]
  end_effector_covariance: 1.0e-8
  covariance: 1.0e-3
manipulability:
  covariance: 1.0e-4
  m_max: auto
  interpolated: true
initialization:
  method: straight_line
  ik_solutions: 20
  ik_seed: 1
output:
  dt: 0.01
