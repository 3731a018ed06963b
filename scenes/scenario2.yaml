# Scenario 2 (after the paper's Sect. 4): 10 obstacles in an arc around a green target cylinder.
# Side grasps only, every object inside the arm's side-grasp band (0.62 .. 0.80 m from the base).
# Scenario 1's five obstacles plus 5 more on the far side of the arc. The paper's optimum is at
# level 5; this layout's is not (see the README's scene table for what was measured).
name: scenario2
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
relocation_zone:
  slots:
    - [0.348, 0.607]
    - [0.348, -0.607]
    - [0.187, -0.674]
    - [0.119, 0.690]
    - [0.268, 0.732]
    - [0.040, -0.779]
    - [0.080, -0.655]
    - [0.319, -0.712]
    - [0.209, -0.752]
    - [0.094, 0.774]
cameras:
  - {name: front, position: [1.55, -0.95, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.5, 0.0, 2.3], lookat: [0.5, 0.0, 0.7], fovy: 45}
