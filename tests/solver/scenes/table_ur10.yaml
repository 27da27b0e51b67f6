description: a UR10 picking a can from above, among objects on a table (clutter benchmark, seed 2, table_ur10_3)
robot: {urdf: ../../../configs/robots/ur10.urdf, tip: tool0}
trajectory: {duration: auto}
start: {position: [0, -2.0, 2.0, -1.571, -1.571, 0]}
obstacles:
  - {name: table, shape: box, size: [1.015, 1.45, 0.04], position: [1.04692, 0.0597336, -0.03], rpy: [0, 0, 0.0569948]}
  - {name: target, shape: cylinder, radius: 0.0279606, length: 0.113539, position: [0.791592, -0.228067, 0.0467696], rpy: [0, 0, 0.0569948]}
  - {name: object_1, shape: cylinder, radius: 0.0325638, length: 0.0641082, position: [0.851412, 0.43648, 0.0220541], rpy: [0, 0, 0.0569948]}
  - {name: object_2, shape: box, size: [0.034285, 0.034285, 0.122953], position: [1.05384, 0.160375, 0.0514767], rpy: [0, 0, 0.0569948]}
  - {name: object_3, shape: box, size: [0.0419537, 0.0419537, 0.105098], position: [0.983134, 0.26262, 0.042549], rpy: [0, 0, 0.0569948]}
  - {name: object_4, shape: box, size: [0.0293647, 0.0293647, 0.184764], position: [1.25562, 0.579693, 0.0823819], rpy: [0, 0, 0.0569948]}
  - {name: object_5, shape: cylinder, radius: 0.0234225, length: 0.150887, position: [1.03769, -0.0973513, 0.0654433], rpy: [0, 0, 0.0569948]}
goal:
  end_effector:
    position: [0.791592, -0.228067, 0.153539]
    rpy: [3.14159, 0, 0.0569948]
