# The arc layout scenario 3 had before the scenarios became two-dimensional clutter, kept for
# the tests and benchmarks that measure its structure: 15 obstacles around a green target cylinder.
# Side grasps only, every object inside the arm's side-grasp band (0.50 .. 0.95 m from the base).
# A chain on the arm's right: O4, O5, O3, O6 and O7 in an arc from the target outwards; O1, O2
# and eight more (O8 .. O15) crowd the left. Five slots on the 0.76 m ring: one per move of the
# optimum (a zone can hold fewer objects than the scene has).
# Measured with the motion layer, physics on (`qtree scene analyze scenes/arc_n15.yaml`):
#   unique optimum O7 -> O6 -> O3 -> O5 -> O4 -> target (tree level 6, as in the paper),
#   1 feasible sequence of xi_t = 3.55e12 (the paper: 20), 266 oracle calls.
#   Every move held by friction alone (no weld); in the hand at most 0.58 mm, 0.1 deg (slip, turn);
#   placed upright within 0.1 deg.
name: arc_n15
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
  place: [0.436, -0.623]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: cylinder, radius: 0.03, height: 0.15, position: [0.733, 0.100], mass: 0.2}
  - {name: O2, shape: cylinder, radius: 0.03, height: 0.15, position: [0.713, 0.197], mass: 0.2}
  - {name: O3, shape: cylinder, radius: 0.03, height: 0.15, position: [0.657, -0.294], mass: 0.2}
  - {name: O4, shape: cylinder, radius: 0.03, height: 0.15, position: [0.733, -0.100], mass: 0.2}
  - {name: O5, shape: cylinder, radius: 0.03, height: 0.15, position: [0.713, -0.197], mass: 0.2}
  - {name: O6, shape: cylinder, radius: 0.03, height: 0.15, position: [0.593, -0.372], mass: 0.2}
  - {name: O7, shape: cylinder, radius: 0.03, height: 0.15, position: [0.526, -0.462], mass: 0.2}
  - {name: O8, shape: box, size: [0.05, 0.05, 0.15], position: [0.680, 0.292], mass: 0.3}
  - {name: O9, shape: cylinder, radius: 0.03, height: 0.15, position: [0.635, 0.380], mass: 0.2}
  - {name: O10, shape: cylinder, radius: 0.03, height: 0.15, position: [0.642, 0.130], mass: 0.2}
  - {name: O11, shape: box, size: [0.05, 0.05, 0.15], position: [0.618, 0.218], mass: 0.3}
  - {name: O12, shape: cylinder, radius: 0.03, height: 0.15, position: [0.581, 0.302], mass: 0.2}
  - {name: O13, shape: box, size: [0.05, 0.05, 0.15], position: [0.607, 0.490], mass: 0.3}
  - {name: O14, shape: cylinder, radius: 0.03, height: 0.15, position: [0.537, 0.383], mass: 0.2}
  - {name: O15, shape: box, size: [0.05, 0.05, 0.15], position: [0.478, 0.455], mass: 0.3}
relocation_zone:
  slots:
    - [0.275, -0.708]
    - [0.084, -0.755]
    - [0.358, 0.670]
    - [0.174, 0.740]
    - [-0.022, 0.760]
cameras:
  - {name: front, position: [1.55, -0.95, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.5, 0.0, 2.3], lookat: [0.5, 0.0, 0.7], fovy: 45}
