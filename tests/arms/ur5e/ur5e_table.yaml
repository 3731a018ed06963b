# A small hand-laid table for the 6-joint arm of ur5e.yaml (tests/arms/ur5e): the box B stands
# before the target, A aside; the optimum is B, then the target. Every object, slot and p_t,f
# inside the arm's band (0.50 .. 0.95 m).
name: ur5e_table
table:
  size: [1.1, 1.7]
  center: [0.45, 0.0]
  height: 0.7
robot:
  description: ur5e.yaml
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
  slots: [[0.40, 0.60], [0.30, 0.66]]
cameras:
  - {name: front, position: [1.5, -0.9, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
