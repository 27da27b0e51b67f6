# The Fig. 3 set-up on the 7-joint Franka Panda (hand TCP): from the ready pose, with joint 4
# near its upper limit, to a folded goal, keeping the arm dexterous on the way. Shows that the
# defaults are not tuned to the UR10.
description: Panda goal-configuration reaching with manipulability maximisation
robot:
  urdf: ../robots/panda.urdf
  tip: panda_hand_tcp
trajectory:
  duration: 6.0
  support_states: 11
  interpolated_per_interval: 8
start:
  position: [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785398]
goal:
  position: [1.2, 0.6, -0.4, -1.0, 0.4, 1.4, 0.3]
manipulability:
  covariance: 1.0e-4
output:
  dt: 0.01
