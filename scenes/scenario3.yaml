# Scenario 3 (after the paper's Sect. 4): 15 obstacles around a green target cylinder.
# Intended structure: a chain O5 -> O4 -> O3 -> O2 -> O1 in front of the target (unique
# optimum at tree level 6), flanked by O6..O15 that close the lateral approaches.
# Side grasps only. Until the motion layer (issue 4) exists this structure is the design
# intent, not a measured fact; `qtree scene analyze` will check it and the figures go here.
name: scenario3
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
  position: [0.700, 0.0]
  place: [0.3, -0.3]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: cylinder, radius: 0.03, height: 0.15, position: [0.615, 0.000], mass: 0.2}
  - {name: O2, shape: cylinder, radius: 0.03, height: 0.15, position: [0.530, 0.000], mass: 0.2}
  - {name: O3, shape: cylinder, radius: 0.03, height: 0.15, position: [0.445, 0.000], mass: 0.2}
  - {name: O4, shape: cylinder, radius: 0.03, height: 0.15, position: [0.360, 0.000], mass: 0.2}
  - {name: O5, shape: cylinder, radius: 0.03, height: 0.15, position: [0.275, 0.000], mass: 0.2}
  - {name: O6, shape: box, size: [0.05, 0.05, 0.15], position: [0.700, 0.085], mass: 0.3}
  - {name: O7, shape: cylinder, radius: 0.03, height: 0.15, position: [0.700, -0.085], mass: 0.2}
  - {name: O8, shape: cylinder, radius: 0.03, height: 0.15, position: [0.615, 0.085], mass: 0.2}
  - {name: O9, shape: box, size: [0.05, 0.05, 0.15], position: [0.615, -0.085], mass: 0.3}
  - {name: O10, shape: cylinder, radius: 0.03, height: 0.15, position: [0.530, 0.085], mass: 0.2}
  - {name: O11, shape: cylinder, radius: 0.03, height: 0.15, position: [0.530, -0.085], mass: 0.2}
  - {name: O12, shape: box, size: [0.05, 0.05, 0.15], position: [0.445, 0.085], mass: 0.3}
  - {name: O13, shape: cylinder, radius: 0.03, height: 0.15, position: [0.445, -0.085], mass: 0.2}
  - {name: O14, shape: cylinder, radius: 0.03, height: 0.15, position: [0.360, 0.085], mass: 0.2}
  - {name: O15, shape: box, size: [0.05, 0.05, 0.15], position: [0.360, -0.085], mass: 0.3}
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
    - [0.44, 0.57]
    - [0.56, 0.57]
    - [0.20, -0.57]
    - [0.32, -0.57]
    - [0.44, -0.57]
cameras:
  - {name: front, position: [1.45, -0.9, 1.55], lookat: [0.45, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.45, 0.0, 2.3], lookat: [0.45, 0.0, 0.7], fovy: 45}
