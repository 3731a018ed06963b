# Scenario 3 (after the paper's Sect. 4): 15 obstacles in an arc around a green target cylinder.
# Side grasps only, every object inside the arm's side-grasp band (0.62 .. 0.80 m from the base).
# Scenario 1's five obstacles plus 10 more on the far side of the arc. The paper's optimum is at
# level 6; this layout's is not (see the README's scene table for what was measured).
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
  position: [0.740, 0.000]
  place: [0.553, -0.395]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: cylinder, radius: 0.03, height: 0.15, position: [0.733, 0.100], mass: 0.2}
  - {name: O2, shape: cylinder, radius: 0.03, height: 0.15, position: [0.713, 0.197], mass: 0.2}
  - {name: O3, shape: cylinder, radius: 0.03, height: 0.15, position: [0.657, -0.294], mass: 0.2}
  - {name: O4, shape: cylinder, radius: 0.03, height: 0.15, position: [0.733, -0.100], mass: 0.2}
  - {name: O5, shape: cylinder, radius: 0.03, height: 0.15, position: [0.713, -0.197], mass: 0.2}
  - {name: O6, shape: box, size: [0.05, 0.05, 0.15], position: [0.635, 0.380], mass: 0.3}
  - {name: O7, shape: cylinder, radius: 0.03, height: 0.15, position: [0.578, 0.462], mass: 0.2}
  - {name: O8, shape: cylinder, radius: 0.03, height: 0.15, position: [0.641, 0.137], mass: 0.2}
  - {name: O9, shape: box, size: [0.05, 0.05, 0.15], position: [0.616, 0.222], mass: 0.3}
  - {name: O10, shape: cylinder, radius: 0.03, height: 0.15, position: [0.581, 0.302], mass: 0.2}
  - {name: O11, shape: cylinder, radius: 0.03, height: 0.15, position: [0.535, 0.378], mass: 0.2}
  - {name: O12, shape: box, size: [0.05, 0.05, 0.15], position: [0.656, 0.449], mass: 0.3}
  - {name: O13, shape: cylinder, radius: 0.03, height: 0.15, position: [0.680, 0.292], mass: 0.2}
  - {name: O14, shape: cylinder, radius: 0.03, height: 0.15, position: [0.479, 0.446], mass: 0.2}
  - {name: O15, shape: box, size: [0.05, 0.05, 0.15], position: [0.510, 0.536], mass: 0.3}
relocation_zone:
  slots:
    - [0.348, 0.607]
    - [0.348, -0.607]
    - [0.187, -0.674]
    - [0.119, 0.690]
    - [0.268, 0.732]
    - [0.040, -0.779]
    - [0.256, 0.587]
    - [0.256, -0.587]
    - [0.109, -0.631]
    - [0.032, 0.639]
    - [-0.006, -0.640]
    - [-0.007, 0.720]
    - [0.354, 0.695]
    - [0.354, -0.695]
    - [0.268, -0.732]
cameras:
  - {name: front, position: [1.55, -0.95, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.5, 0.0, 2.3], lookat: [0.5, 0.0, 0.7], fovy: 45}
