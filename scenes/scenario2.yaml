# Scenario 2 (after the paper's Sect. 4): 10 obstacles around a green target cylinder.
# Intended structure: a chain O4 -> O3 -> O2 -> O1 in front of the target (unique optimum at
# tree level 5), flanked by O5..O10 that close the lateral approaches.
# Side grasps only. Until the motion layer (issue 4) exists this structure is the design
# intent, not a measured fact; `qtree scene analyze` will check it and the figures go here.
name: scenario2
table:
  size: [1.0, 1.4]
  center: [0.42, 0.0]
  height: 0.7
robot:
  base: [0.0, 0.0]
target:
  name: target
  shape: cylinder
  radius: 0.03
  height: 0.14
  position: [0.660, 0.0]
  place: [0.3, -0.3]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: cylinder, radius: 0.03, height: 0.15, position: [0.575, 0.000], mass: 0.2}
  - {name: O2, shape: cylinder, radius: 0.03, height: 0.15, position: [0.490, 0.000], mass: 0.2}
  - {name: O3, shape: cylinder, radius: 0.03, height: 0.15, position: [0.405, 0.000], mass: 0.2}
  - {name: O4, shape: cylinder, radius: 0.03, height: 0.15, position: [0.320, 0.000], mass: 0.2}
  - {name: O5, shape: cylinder, radius: 0.03, height: 0.15, position: [0.660, 0.085], mass: 0.2}
  - {name: O6, shape: box, size: [0.05, 0.05, 0.15], position: [0.660, -0.085], mass: 0.3}
  - {name: O7, shape: cylinder, radius: 0.03, height: 0.15, position: [0.575, 0.085], mass: 0.2}
  - {name: O8, shape: cylinder, radius: 0.03, height: 0.15, position: [0.575, -0.085], mass: 0.2}
  - {name: O9, shape: box, size: [0.05, 0.05, 0.15], position: [0.490, 0.085], mass: 0.3}
  - {name: O10, shape: cylinder, radius: 0.03, height: 0.15, position: [0.490, -0.085], mass: 0.2}
relocation_zone:
  slots:
    - [0.20, 0.45]
    - [0.32, 0.45]
    - [0.44, 0.45]
    - [0.56, 0.45]
    - [0.20, -0.45]
    - [0.32, -0.45]
    - [0.44, -0.45]
    - [0.56, -0.45]
    - [0.20, 0.57]
    - [0.32, 0.57]
cameras:
  - {name: front, position: [1.45, -0.9, 1.55], lookat: [0.45, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.45, 0.0, 2.3], lookat: [0.45, 0.0, 0.7], fovy: 45}
