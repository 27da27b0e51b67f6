robot:
  urdf: iiwa14.urdf
start:
  position: [0, 0, 0]
goal:
  position: [.nan, 1, 2, 3, 4, 5, 6]
colour: blue
