# A small test scene: a mug (mesh from assets/) and a box beside a target bottle (mesh).
name: mesh_test
table:
  size: [1.1, 1.8]
  center: [0.45, 0.0]
  height: 0.7
robot:
  base: [0.0, 0.0]
target:
  name: bottle
  shape: mesh
  mesh: ../assets/bottle.obj
  position: [0.76, 0.0]
  place: [0.55, -0.4]
  mass: 0.3
obstacles:
  - {name: mug, shape: mesh, mesh: ../assets/mug.obj, position: [0.66, 0.0], mass: 0.25}
  - {name: block, shape: box, size: [0.05, 0.05, 0.12], position: [0.74, 0.13], mass: 0.2}
relocation_zone:
  slots: [[0.45, 0.5], [0.35, 0.6]]
