# The arc layout scenario 2 had before the scenarios became two-dimensional clutter, kept for
# the tests and benchmarks that measure its structure: 10 obstacles around a green target cylinder.
# Side grasps only, every object inside the arm's side-grasp band (0.50 .. 0.95 m from the base).
# A chain on the arm's right (negative bearings): O4 and O5 flank the target's right side, O3
# and O6 continue the arc. O1, O2 and O7 .. O9 crowd the left and stay put; O10, at the left
# end, can be moved at any time (the alternatives).
# Measured with the motion layer, physics on (`qtree scene analyze scenes/arc_n10.yaml`):
#   unique optimum O6 -> O3 -> O5 -> O4 -> target (tree level 5, as in the paper), 1 feasible
#   sequence of xi_t = 9864100 (the paper: 20), 343 oracle calls.
#   Every move held by friction alone (no weld); in the hand at most 0.72 mm, 0.1 deg (slip, turn);
#   placed upright within 0.1 deg.
name: arc_n10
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
  place: [0.474, -0.488]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: cylinder, radius: 0.03, height: 0.15, position: [0.733, 0.100], mass: 0.2}
  - {name: O2, shape: cylinder, radius: 0.03, height: 0.15, position: [0.713, 0.197], mass: 0.2}
  - {name: O3, shape: cylinder, radius: 0.03, height: 0.15, position: [0.657, -0.294], mass: 0.2}
  - {name: O4, shape: cylinder, radius: 0.03, height: 0.15, position: [0.733, -0.100], mass: 0.2}
  - {name: O5, shape: cylinder, radius: 0.03, height: 0.15, position: [0.713, -0.197], mass: 0.2}
  - {name: O6, shape: cylinder, radius: 0.03, height: 0.15, position: [0.593, -0.372], mass: 0.2}
  - {name: O7, shape: box, size: [0.05, 0.05, 0.15], position: [0.680, 0.292], mass: 0.3}
  - {name: O8, shape: cylinder, radius: 0.03, height: 0.15, position: [0.635, 0.380], mass: 0.2}
  - {name: O9, shape: cylinder, radius: 0.03, height: 0.15, position: [0.581, 0.302], mass: 0.2}
  - {name: O10, shape: box, size: [0.05, 0.05, 0.15], position: [0.556, 0.488], mass: 0.3}
relocation_zone:
  slots:
    - [0.348, -0.607]
    - [0.348, 0.607]
    - [0.187, -0.674]
    - [0.119, 0.690]
    - [0.268, 0.732]
    - [0.040, -0.779]
    - [0.077, -0.635]
    - [0.304, -0.718]
    - [0.232, -0.597]
    - [0.078, 0.776]
cameras:
  - {name: front, position: [1.55, -0.95, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.5, 0.0, 2.3], lookat: [0.5, 0.0, 0.7], fovy: 45}
