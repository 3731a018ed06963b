# A small test scene: one free obstacle, and the target behind a box.
name: /tmp/x/escaped
table:
  size: [1.1, 1.7]
  center: [0.45, 0.0]
  height: 0.7
robot:
  base: [0.0, 0.0]
target:
  name: target
  shape: cylinder
  radius: 0.03
  height: 0.14
  position: [0.78, 0.0]
  place: [0.58, -0.42]
  mass: 0.2
obstacles:
  - {name: A, shape: cylinder, radius: 0.03, height: 0.15, position: [0.62, 0.38], mass: 0.2}
  - {name: B, shape: box, size: [0.05, 0.05, 0.15], position: [0.67, 0.0], mass: 0.3}
relocation_zone:
  slots: [[0.46, 0.55], [0.36, 0.62]]
cameras:
  - {name: front, position: [1.5, -0.9, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
