robot: {urdf: planar3.urdf, tip: tip}
trajectory: {duration: 4, support_states: 5, interpolated_per_interval: 2, qc: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
start: {position: [0, 0.5, 0.5], fixed: false, velocity: free, covariance: 1e-3}
goal: {position: [1, 0.5, -0.5], velocity: [0, 0, 0], velocity_covariance: 1e-2}
manipulability: {enabled: true, covariance: 1e-3, c: 0.1, m_max: auto, rows: translational, interpolated: false}
state_priors: [{index: 2, mean: initial, covariance: 1e-2, velocity_covariance: 1}]
limits: {position: true, velocity: true, interpolated: true, covariance: 1e-6, margin: 0.01, max_velocity: [1, 1, 1]}
initialization: {method: waypoints, waypoints: [[0.5, 0.5, 0]]}
solver: {max_iterations: 5, function_tolerance: 1e-4, gradient_tolerance: 1e-10, parameter_tolerance: 1e-8, linear_solver: dense_qr}
output: {dt: 0.1}
requirements: {boundary_tolerance: 0.01, limit_tolerance: 0.001}
