robot: {urdf: ur10.urdf}
trajectory: {duration: auto, support_states: 6, interpolated_per_interval: 2, qc: 1.0e6}
start: {position: [0.3, -1.2, 1.0, -1.9, -1.57, 0.4]}
goal: {end_effector: [0.4, 0.3, 0.4], covariance: 1.0e-3, end_effector_covariance: 1.0e-10}
manipulability: {covariance: 0.0013, m_max: auto, interpolated: false}
limits: {max_velocity: 1.0471975511965976, margin: 0.03, retime: true}
initialization: {method: straight_line, ik_solutions: 3, ik_seed: 2}
planner: chiaverini_dls
baselines:
  zhang_qp: {kappa: 200, beta: 0.5, mu: 5}
  chiaverini_dls: {gain: 0.25, beta: 0, epsilon: 0.2, lambda_max: 0.2}
output: {dt: 0.02}
