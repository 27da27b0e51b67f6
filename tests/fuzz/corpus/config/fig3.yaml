# Fig. 3 of Marić et al. (IROS 2019): the UR10 reaches a goal configuration in 10 s from a
# near-singular start (elbow almost straight, m(0) = 1.5e-4; the paper's m(0) = 1.36e-4) to a
# dexterous goal (m = 0.22; the paper's 0.237), initialised with a straight line in joint space.
description: UR10 goal-configuration reaching from a near-singular start (paper Fig. 3)
robot:
  urdf: ur10.urdf
trajectory:
  duration: 10.0
  support_states: 11
  interpolated_per_interval: 8     # 11 + 10*8 = 91 evaluation points (the paper: 89)
  qc: 1.0e5
start:
  position: [0.3, -1.2, 0.001, -1.9, -1.5707963, 0.4]
  velocity: [0, 0, 0, 0, 0, 0]
  covariance: 1.0e-3
goal:
  position: [1.0, -1.4, 1.0, -1.2, -1.5707963, 0.5]
  velocity: [0, 0, 0, 0, 0, 0]
  covariance: 1.0e-3
manipulability:
  covariance: 1.0e-4   # Σ_S; the paper also shows 2e-4 and 3e-4
  rows: all
  m_max: auto
  interpolated: true
initialization: straight_line
output:
  dt: 0.01
