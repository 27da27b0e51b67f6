# The UR10's tip along a 0.9 m straight line at constant speed (0.1 m/s for 9 s), the end
# state left to the optimiser: an end-effector factor holds the tip on the path at every
# support and interpolated state, and the manipulability factors spend the three free
# (rotational) degrees of freedom on dexterity. `path_tracked` checks every dense sample within
# 1 mm; the initial trajectory is inverse kinematics along the line from the start.
description: UR10 tip following a 0.9 m straight line with manipulability in the null space
robot:
  urdf: ../robots/ur10.urdf
trajectory:
  support_states: 19
  interpolated_per_interval: 8
  qc: 1.0e-3
start:
  position: [0.0, -1.3, 1.6, -1.9, 0.3, 0.0]
goal:
  position: free
manipulability:
  covariance: 1.0e-4
end_effector_path:
  points:
    - [0.0, 0.825303, 0.252023, 0.578485]
    - [9.0, 0.825303, -0.647977, 0.578485]
  interpolation: linear
  tolerance: {position: 0.001}
output:
  dt: 0.01
