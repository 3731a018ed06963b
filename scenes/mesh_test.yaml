# A small test scene: a mug (mesh from assets/) and a box beside a target bottle (mesh).
name: mesh_test
table:
  size: [1.0, 1.4]
  center: [0.42, 0.0]
  height: 0.7
robot:
  base: [0.0, 0.0]
target:
  name: bottle
  shape: mesh
  mesh: ../assets/bottle.obj
  position: [0.55, 0.0]
  place: [0.3, -0.3]
  mass: 0.3
obstacles:
  - {name: mug, shape: mesh, mesh: ../assets/mug.obj, position: [0.45, 0.0], mass: 0.25}
  - {name: block, shape: box, size: [0.05, 0.05, 0.12], position: [0.55, 0.12], mass: 0.2}
relocation_zone:
  slots: [[0.3, 0.45], [0.42, 0.45]]
