robot: {urdf: ur10.urdf}
start: {position: [0.3, -1.2, 0.001, -1.9, -1.5707963, 0.4]}
goal: {position: [1.0, -1.4, 1.0, -1.2, -1.5707963, 0.5], fixed: false}
end_effector: {position: [0.3, 0.7, 0.75], index: -1, covariance: 1e-8}
limits: {velocity_margin: 0.03}
requirements: {tip_tolerance: 0.001}
