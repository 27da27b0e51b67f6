description: a UR10 reaching into a shelf to a joint goal past a flipped wrist (clutter benchmark, seed 1, shelf_ur10_2)
robot: {urdf: ../../../configs/robots/ur10.urdf, tip: tool0}
trajectory: {duration: auto}
start: {position: [0, -2.0, 2.0, -1.571, -1.571, 0]}
obstacles:
  - {name: board_0, shape: box, size: [0.464, 1.015, 0.02], position: [0.787378, -0.071802, 0.174], rpy: [0, 0, -0.0909398]}
  - {name: board_1, shape: box, size: [0.464, 1.015, 0.02], position: [0.787378, -0.071802, 0.609], rpy: [0, 0, -0.0909398]}
  - {name: board_2, shape: box, size: [0.464, 1.015, 0.02], position: [0.787378, -0.071802, 1.044], rpy: [0, 0, -0.0909398]}
  - {name: side_left, shape: box, size: [0.464, 0.02, 0.89], position: [0.834374, 0.44356, 0.609], rpy: [0, 0, -0.0909398]}
  - {name: side_right, shape: box, size: [0.464, 0.02, 0.89], position: [0.740381, -0.587164, 0.609], rpy: [0, 0, -0.0909398]}
  - {name: back, shape: box, size: [0.02, 1.015, 0.89], position: [1.02838, -0.0937791, 0.609], rpy: [0, 0, -0.0909398]}
  - {name: target, shape: box, size: [0.0663629, 0.0663629, 0.118917], position: [0.669061, 0.275324, 0.678459], rpy: [0, 0, -0.0909398]}
  - {name: object_1, shape: cylinder, radius: 0.0353313, length: 0.0815879, position: [0.775771, -0.246602, 0.659794], rpy: [0, 0, -0.0909398]}
  - {name: object_2, shape: cylinder, radius: 0.0390724, length: 0.0990053, position: [0.765224, -0.332534, 0.668503], rpy: [0, 0, -0.0909398]}
  - {name: object_3, shape: cylinder, radius: 0.0274676, length: 0.0894395, position: [0.614141, 0.00630636, 0.66372], rpy: [0, 0, -0.0909398]}
goal: {position: [0.24262119173826643, -1.6030514144620556, 1.5064879814904539, 0.096567610839845525, -4.3788271867467872, -1.5707947665667055]}
