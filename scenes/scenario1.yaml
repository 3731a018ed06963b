# Scenario 1 (after the paper's Sect. 4): 5 obstacles in an arc around a green target cylinder.
# Side grasps only, every object inside the arm's side-grasp band (0.50 .. 0.95 m from the base).
# O4 and O5 flank the target's right side, O3 continues the arc; O1 and O2 on the left.
# Measured with the motion layer, physics on (`qtree scene analyze scenes/scenario1.yaml`):
#   unique optimum O3 -> O5 -> O4 -> target (tree level 4, as in the paper), 1 feasible
#   sequence of xi_t = 325 (the paper: 10), 18 oracle calls.
#   Every move held by friction alone (no weld); in the hand at most 3.0 mm, 0.5 deg (slip, turn);
#   placed upright within 0.1 deg.
name: scenario1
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
  - {name: O2, shape: cylinder, radius: 0.03, height: 0.15, position: [0.686, 0.183], mass: 0.2}
  - {name: O3, shape: cylinder, radius: 0.03, height: 0.15, position: [0.657, -0.294], mass: 0.2}
  - {name: O4, shape: cylinder, radius: 0.03, height: 0.15, position: [0.733, -0.100], mass: 0.2}
  - {name: O5, shape: cylinder, radius: 0.03, height: 0.15, position: [0.713, -0.197], mass: 0.2}
relocation_zone:
  slots:
    - [0.348, -0.607]
    - [0.348, 0.607]
    - [0.187, -0.674]
    - [0.119, 0.690]
    - [0.268, 0.732]
    - [0.040, -0.779]
cameras:
  - {name: front, position: [1.55, -0.95, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.5, 0.0, 2.3], lookat: [0.5, 0.0, 0.7], fovy: 45}
