# fig4_table_obstacle.yaml with a hand-made initial path instead of RRT-Connect's: a
# collision-free detour over the table that stretches the arm out over it, through the elbow
# singularity (m = 3e-5 at t = 5 s, where a 1 cm/s tip motion along x needs 437 rad/s).
description: UR10 around a table from a hand-made, nearly singular collision-free path (paper Fig. 4 variant)
robot:
  urdf: ../robots/ur10.urdf
trajectory:
  duration: 10.0
  support_states: 11
  interpolated_per_interval: 8
  qc: 1.0e5
start:
  position: [1.4, -0.3, 1.2, -2.4, -1.5707963, 0.0]
  velocity: [0, 0, 0, 0, 0, 0]
  covariance: 1.0e-3
goal:
  position: [-1.4, -0.3, 1.2, -2.4, -1.5707963, 0.0]
  velocity: [0, 0, 0, 0, 0, 0]
  covariance: 1.0e-3
manipulability:
  covariance: 1.0e-4
  m_max: auto
  interpolated: true
# The paper's prior at the fifth support state (4 s here: 11 states over 10 s), equal to the
# initial trajectory there.
state_priors:
  - {index: 4, mean: initial, covariance: 1.0e-3}
obstacles:   # a table: top and four legs, in front of the robot
  - {name: table_top, shape: box, size: [0.7, 1.2, 0.05], position: [0.95, 0.0, 0.15]}
  - {name: leg_1, shape: cylinder, radius: 0.03, length: 0.125, position: [0.65, 0.55, 0.0625]}
  - {name: leg_2, shape: cylinder, radius: 0.03, length: 0.125, position: [0.65, -0.55, 0.0625]}
  - {name: leg_3, shape: cylinder, radius: 0.03, length: 0.125, position: [1.25, 0.55, 0.0625]}
  - {name: leg_4, shape: cylinder, radius: 0.03, length: 0.125, position: [1.25, -0.55, 0.0625]}
collision:
  epsilon: 0.05
  covariance: 1.0e-6
  interpolated: true
initialization:
  method: waypoints
  waypoints:
    - [0.7, -0.9, 0.6, -1.9, -1.5707963, 0.0]
    - [0.0, -0.4, 0.0005, -1.5, -1.5707963, 0.0]
    - [-0.7, -0.9, 0.6, -1.9, -1.5707963, 0.0]
# LM from a small first trust region: the hinges only act within epsilon, so Ceres' default
# (1e4, a nearly Gauss-Newton first step) jumps through the table top, which the linearisation
# does not see, and LM then spends ~100 iterations climbing back out (docs/results.md, Fig. 4).
# The looser stopping rule ends the crawl along the table once the result has settled.
solver:
  initial_trust_region_radius: 0.5
  function_tolerance: 3.0e-3
output:
  dt: 0.01
