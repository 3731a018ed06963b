# Scenario 1 (after the paper's Sect. 4): 5 obstacles, cylinders and boxes, and a fixed crate,
# round a green target cylinder, on a table that surrounds the arm.
# On the target's right a chain on the 0.72-0.74 m ring (O4 beside it, O5, then the box O3 at
# its end, each in the way of the next one in); on its left a crate (a fixture: never moved)
# closes that side; behind-left, 30 deg round, two objects apart from the chain, the cylinder
# O1 at 0.65 m and the box O2 behind it at 0.76 m (O2 free once O1 is moved).
# Ten slots at the sides and behind the arm (+-74 to +-138 deg), p_t,f inside the ring at -35 deg.
# Measured with the motion layer, physics on (`qtree scene analyze scenes/scenario1.yaml`):
#   unique optimum O3 -> O5 -> O4 -> target (tree level 4, as in the paper), 15 feasible
#   sequences of xi_t = 325 (the paper: 10), 83 oracle calls (48 feasible).
#   Every move held by friction alone (no weld); in the hand at most 0.95 mm, 0.2 deg (slip, turn);
#   placed upright within 0.1 deg.
name: scenario1
table:
  size: [2, 2]
  center: [0, 0]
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
