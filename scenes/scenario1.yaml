# Scenario 1 (after the paper's Sect. 4): 5 obstacles around a green target cylinder.
# Side grasps only. Intended structure: the target is reachable only after relocating the chain
# O3 -> O2 -> O1 in front of it (tree level 4), with few alternatives through O4 and O5.
# Whether the layout really has this structure is checked with the motion layer
# (`qtree scene analyze`, issue 4); until then it is the design intent, not a measured fact.
name: scenario1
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
  position: [0.62, 0.0]
  place: [0.32, -0.3]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: cylinder, radius: 0.032, height: 0.16, position: [0.535, 0.0], mass: 0.25}
  - {name: O2, shape: box, size: [0.05, 0.06, 0.15], position: [0.45, 0.0], mass: 0.3}
  - {name: O3, shape: cylinder, radius: 0.03, height: 0.13, position: [0.365, 0.0], mass: 0.2}
  - {name: O4, shape: cylinder, radius: 0.03, height: 0.15, position: [0.62, 0.085], mass: 0.2}
  - {name: O5, shape: cylinder, radius: 0.03, height: 0.15, position: [0.62, -0.085], mass: 0.2}
relocation_zone:
  slots: [[0.25, 0.45], [0.37, 0.45], [0.49, 0.45], [0.25, -0.5], [0.37, -0.5], [0.49, -0.5]]
cameras:
  - {name: front, position: [1.45, -0.9, 1.55], lookat: [0.45, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.45, 0.0, 2.3], lookat: [0.45, 0.0, 0.7], fovy: 45}
