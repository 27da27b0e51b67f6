description: >
  The example arm (collision meshes through package://, bodies fitted to them) swings from one
  side of a box to the other; docs/own_robot.md walks through it.
robot:
  urdf: ../robots/example_arm_description/urdf/example_arm.urdf
  package_paths: [../robots]   # holds example_arm_description/
trajectory:
  duration: 6.0
  support_states: 11
start:
  position: [1.2, -0.6, 1.4, 0.0]
goal:
  position: [-1.2, -0.6, 1.4, 0.0]
obstacles:
  - {name: crate, shape: box, size: [0.3, 0.4, 0.3], position: [0.55, 0.0, 0.15]}
collision:
  self_pairs: [[shoulder_link, forearm_link]]
initialization:
  method: planner
  planner: {seed: 1, max_iterations: 20000, clearance: 0.02, resolution: 0.01}
