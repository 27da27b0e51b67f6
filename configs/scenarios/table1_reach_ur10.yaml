# One problem of the paper's Table I (Sec. V-C), with its parameters: the UR10 reaches the tip
# position (0.4, 0.3, 0.4) m from the first of the harness's seeded random starts
# (`manipopt-bench table1`, docs/benchmarks.md), 50 support states, Qc = 1e6·I, Σ_S = 0.0013,
# Σ_θ = 1e-3, |θ̇| ≤ π/3 rad/s, output every 0.02 s, the best straight line to 20 IK solutions.
# The duration follows from the chosen goal configuration (duration: auto), and retiming removes
# what the soft speed hinges leave over the limit. Compare with a baseline:
#   build/bin/manipopt solve configs/scenarios/table1_reach_ur10.yaml --set planner=zhang_qp
description: UR10 reaching a tip position, Table I settings (problem 0 of seed 1)
robot:
  urdf: ../robots/ur10.urdf
trajectory:
  duration: auto
  support_states: 50
  interpolated_per_interval: 2
  qc: 1.0e6
start:
  position: [-2.2638085553569898, -2.2481626705344109, -0.30164728975779553, -2.9615959533486991, -0.92192459213021483, 2.5435030378344647]
goal:
  end_effector: [0.4, 0.3, 0.4]
  end_effector_covariance: 1.0e-10
  covariance: 1.0e-3
manipulability:
  covariance: 0.0013
  m_max: auto
limits:
  max_velocity: 1.0471975511965976
  margin: 0.03
initialization:
  method: straight_line
  ik_solutions: 20
solver:
  max_iterations: 500   # every one of the 50 problems converges within it (docs/results.md)
output:
  dt: 0.02
