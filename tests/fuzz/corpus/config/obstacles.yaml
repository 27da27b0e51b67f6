robot: {urdf: ur10.urdf}
start: {position: [0, -0.3, 1.2, -2.4, -1.5707963, 0]}
goal: {position: [1, -0.3, 1.2, -2.4, -1.5707963, 0]}
obstacles:
  - {name: top, shape: box, size: [0.7, 1.2, 0.05], position: [0.95, 0, 0.15], rpy: [0, 0.1, 0]}
  - {name: leg, shape: cylinder, radius: 0.03, length: 0.125, position: [0.65, 0.55, 0.0625]}
  - {name: ball, shape: sphere, radius: 0.2, position: [0.5, 0.2, 0.6]}
  - {name: bar, shape: capsule, radius: 0.05, length: 0.8, quaternion: [0, 0.7071, 0, 0.7071], position: [0.6, 0, 0.3]}
collision:
  epsilon: 0.1
  covariance: 1e-4
  interpolated: false
  check_step: 0.01
  bodies:
    - {link: forearm_link, shape: capsule, radius: 0.06, length: 0.57, position: [-0.28, 0, 0], rpy: [0, 1.57, 0]}
    - {name: hand, link: wrist_3_link, shape: sphere, radius: 0.05}
initialization: {method: planner, planner: {seed: 3, max_iterations: 100, clearance: 0.01, resolution: 0.02}}
requirements: {min_clearance: 0.001}
