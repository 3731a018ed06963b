# Scenario 3 (after the paper's Sect. 4): 15 obstacles in two rows around a green target.
# Side grasps only, every object inside the arm's side-grasp band (0.62 .. 0.80 m from the base).
# Not yet measured with the motion layer: the structure of the paper's scenario is the intent only.
name: scenario3
table:
  size: [1.1, 1.8]
  center: [0.45, 0.0]
  height: 0.7
robot:
  base: [0.0, 0.0]
target:
  name: target
  shape: cylinder
  radius: 0.03
  height: 0.14
  position: [0.778, 0.049]
  place: [0.529, -0.394]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: cylinder, radius: 0.03, height: 0.15, position: [0.684, 0.043], mass: 0.2}
  - {name: O2, shape: cylinder, radius: 0.03, height: 0.15, position: [0.778, -0.049], mass: 0.2}
  - {name: O3, shape: box, size: [0.05, 0.05, 0.15], position: [0.766, 0.145], mass: 0.3}
  - {name: O4, shape: cylinder, radius: 0.03, height: 0.15, position: [0.684, -0.043], mass: 0.2}
  - {name: O5, shape: cylinder, radius: 0.03, height: 0.15, position: [0.673, 0.128], mass: 0.2}
  - {name: O6, shape: box, size: [0.05, 0.05, 0.15], position: [0.766, -0.145], mass: 0.3}
  - {name: O7, shape: cylinder, radius: 0.03, height: 0.15, position: [0.742, 0.240], mass: 0.2}
  - {name: O8, shape: cylinder, radius: 0.03, height: 0.15, position: [0.673, -0.128], mass: 0.2}
  - {name: O9, shape: box, size: [0.05, 0.05, 0.15], position: [0.652, 0.211], mass: 0.3}
  - {name: O10, shape: cylinder, radius: 0.03, height: 0.15, position: [0.742, -0.240], mass: 0.2}
  - {name: O11, shape: cylinder, radius: 0.03, height: 0.15, position: [0.707, 0.330], mass: 0.2}
  - {name: O12, shape: box, size: [0.05, 0.05, 0.15], position: [0.652, -0.211], mass: 0.3}
  - {name: O13, shape: cylinder, radius: 0.03, height: 0.15, position: [0.620, 0.290], mass: 0.2}
  - {name: O14, shape: cylinder, radius: 0.03, height: 0.15, position: [0.707, -0.330], mass: 0.2}
  - {name: O15, shape: box, size: [0.05, 0.05, 0.15], position: [0.620, -0.290], mass: 0.3}
relocation_zone:
  slots:
    - [0.348, 0.607]
    - [0.348, -0.607]
    - [0.273, 0.645]
    - [0.273, -0.645]
    - [0.194, 0.673]
    - [0.194, -0.673]
    - [0.112, 0.691]
    - [0.112, -0.691]
    - [0.388, 0.677]
    - [0.388, -0.677]
    - [0.304, 0.718]
    - [0.304, -0.718]
    - [0.216, 0.749]
    - [0.216, -0.749]
    - [0.125, 0.770]
cameras:
  - {name: front, position: [1.55, -0.95, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.5, 0.0, 2.3], lookat: [0.5, 0.0, 0.7], fovy: 45}
