description: a UR10 reaching into the middle cubby of a shelf unit (clutter benchmark, seed 1, cubby_ur10_0)
robot: {urdf: ../../../configs/robots/ur10.urdf, tip: tool0}
trajectory: {duration: auto}
start: {position: [0, -2.0, 2.0, -1.571, -1.571, 0]}
obstacles:
  - {name: shelf_0, shape: box, size: [0.435, 0.812, 0.02], position: [0.66651, 0.375238, 0.184], rpy: [0, 0, 0.512761]}
  - {name: wall_0, shape: box, size: [0.435, 0.02, 0.812], position: [0.860782, 0.0301659, 0.58], rpy: [0, 0, 0.512761]}
  - {name: shelf_1, shape: box, size: [0.435, 0.812, 0.02], position: [0.66651, 0.375238, 0.58], rpy: [0, 0, 0.512761]}
  - {name: wall_1, shape: box, size: [0.435, 0.02, 0.812], position: [0.66651, 0.375238, 0.58], rpy: [0, 0, 0.512761]}
  - {name: shelf_2, shape: box, size: [0.435, 0.812, 0.02], position: [0.66651, 0.375238, 0.976], rpy: [0, 0, 0.512761]}
  - {name: wall_2, shape: box, size: [0.435, 0.02, 0.812], position: [0.472238, 0.72031, 0.58], rpy: [0, 0, 0.512761]}
  - {name: back, shape: box, size: [0.02, 0.812, 0.812], position: [0.864752, 0.486846, 0.58], rpy: [0, 0, 0.512761]}
  - {name: target, shape: cylinder, radius: 0.0316243, length: 0.133185, position: [0.468229, 0.485954, 0.656592], rpy: [0, 0, 0.512761]}
goal: {position: [0.57508404242772893, -1.7137890965049341, 1.6451721807018718, 0.068620239725374413, -4.6500659056814211, -1.5707961549995448]}
