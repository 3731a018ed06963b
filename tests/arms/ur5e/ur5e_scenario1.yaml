# Scenario 1's table (scenes/scenario1.yaml) laid for the 6-joint arm of ur5e.yaml (its band
# 0.50 .. 0.95 m holds every object, slot and p_t,f): a user's own arm, planned.
name: ur5e_scenario1
table:
  size: [2, 2]
  center: [0, 0]
  height: 0.7
robot:
  description: ur5e.yaml
  base: [0.0, 0.0]
target:
  name: target
  shape: cylinder
  radius: 0.03
  height: 0.14
  position: [0.740, 0.000]
  place: [0.553, -0.395]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: cylinder, radius: 0.03, height: 0.15, position: [0.560, 0.330], mass: 0.2}
  - {name: O2, shape: box, size: [0.05, 0.05, 0.15], position: [0.645, 0.405], yaw: 0.4, mass: 0.2}
  - {name: O3, shape: box, size: [0.05, 0.05, 0.15], position: [0.657, -0.294], yaw: -0.42, mass: 0.2}
  - {name: O4, shape: cylinder, radius: 0.03, height: 0.15, position: [0.733, -0.100], mass: 0.2}
  - {name: O5, shape: cylinder, radius: 0.03, height: 0.15, position: [0.713, -0.197], mass: 0.2}
fixtures:
  - {name: crate, shape: box, size: [0.22, 0.08, 0.20], position: [0.735, 0.140], yaw: 0.19}
relocation_zone:
  slots:
    - [0.2040, -0.7113]
    - [0.2040, 0.7113]
    - [0.0000, -0.7400]
    - [0.0000, 0.7400]
    - [-0.2040, -0.7113]
    - [-0.2040, 0.7113]
    - [-0.3921, -0.6276]
    - [-0.3921, 0.6276]
    - [-0.5499, -0.4952]
    - [-0.5499, 0.4952]
cameras:
  - {name: front, position: [1.55, -0.95, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.3, 0.0, 2.4], lookat: [0.3, 0.0, 0.7], fovy: 60}
