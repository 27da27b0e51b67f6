# Fig. 4 of Marić et al. (IROS 2019): the UR10 swings from one side of a table to the other.
# The straight line in joint space sweeps the forearm through the table top; OMPL's RRT-Connect
# (seeded, deterministic) finds a collision-free path over it, which passes close to the elbow
# singularity (min m = 6.6e-5; a 1 cm/s tip motion along x needs up to 43 rad/s on it). The
# optimiser keeps it collision-free and moves it away from the singularity.
description: UR10 around a table-shaped obstacle from an RRT-Connect path (paper Fig. 4)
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
  method: planner
  planner: {seed: 2, max_iterations: 20000, clearance: 0.02, resolution: 0.01}
# LM from a small first trust region: the hinges only act within epsilon, so Ceres' default
# (1e4, a nearly Gauss-Newton first step) jumps through the table top, which the linearisation
# does not see, and LM then spends ~100 iterations climbing back out (docs/results.md, Fig. 4).
# The looser stopping rule ends the crawl along the table once the result has settled.
solver:
  initial_trust_region_radius: 0.5
  function_tolerance: 3.0e-3
output:
  dt: 0.01
