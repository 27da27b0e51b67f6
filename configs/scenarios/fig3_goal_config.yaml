# Fig. 3 of Marić et al. (IROS 2019): the UR10 reaches a goal configuration in 10 s from a
# near-singular start (elbow almost straight, m(0) = 1.5e-4; the paper's m(0) = 1.36e-4) to a
# dexterous goal (m = 0.22; the paper's 0.237), initialised with a straight line in joint space.
description: UR10 goal-configuration reaching from a near-singular start (paper Fig. 3)
robot:
  urdf: ../robots/ur10.urdf
trajectory:
  duration: 10.0
  support_states: 11
  interpolated_per_interval: 8     # 11 + 10*8 = 91 evaluation points (the paper: 89)
  # The paper prints Qc = 1e5. Under the UR10's speed limits that prior is inert (1e-7 of the
  # objective): every Σ_S leaves the singular start at the speed limit and Fig. 3d's smoothness
  # trend does not appear. 1e-3 is the weakest decade at which no Σ_S of Fig. 3 reaches the
  # limit, so smoothness and manipulability trade off as in the paper (docs/results.md).
  qc: 1.0e-3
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
