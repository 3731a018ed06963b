# Scenario 2 (after the paper's Sect. 4): 10 obstacles, cylinders, a box and a mug (mesh),
# in two rows round a green target cylinder, on a table that surrounds the arm.
# Laid out by `qtree scene generate --obstacles 10 --level 5 --seed 1` (its chain layout, names
# shuffled), then O6 of the second row made a mug. On the 0.706 m ring: the target at +2.8 deg,
# a chain to its right (O1, O5, O7, O9 outwards, each in the way of the next one in; O9 at the
# end stands apart), an arc of five to its left (O4, O2, O3, O8, O10; O10 at its end is free);
# the mug behind the left arc (0.82 m). Ten slots at the sides and behind the arm (+-74 to
# +-132 deg), p_t,f inside the ring past the chain's end.
# Measured with the motion layer, physics on (`qtree scene analyze scenes/scenario2.yaml`):
#   unique optimum O9 -> O7 -> O5 -> O1 -> target (tree level 5, as in the paper), 126 feasible
#   sequences of xi_t = 9864100 (the paper: 20), 1163 oracle calls (376 asked of physics, all feasible).
#   Every move held by friction alone (no weld); in the hand at most 1.1 mm, 0.2 deg (slip, turn);
#   placed upright within 0.1 deg.
name: scenario2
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
  position: [0.7052, 0.0343]
  place: [0.4971, -0.4032]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: cylinder, radius: 0.0325, height: 0.1211, position: [0.7027, -0.0687], mass: 0.221}
  - {name: O2, shape: cylinder, radius: 0.0323, height: 0.1219, position: [0.6655, 0.2359], mass: 0.189}
  - {name: O3, shape: cylinder, radius: 0.0326, height: 0.1699, position: [0.6241, 0.3302], mass: 0.281}
  - {name: O4, shape: cylinder, radius: 0.0294, height: 0.1396, position: [0.6927, 0.1365], mass: 0.179}
  - {name: O5, shape: cylinder, radius: 0.0317, height: 0.1245, position: [0.6852, -0.1702], mass: 0.183}
  - {name: O6, shape: mesh, mesh: ../assets/mug.obj, position: [0.7791, 0.2427], mass: 0.250}
  - {name: O7, shape: cylinder, radius: 0.0286, height: 0.1602, position: [0.6532, -0.2681], mass: 0.193}
  - {name: O8, shape: box, size: [0.0451, 0.0451, 0.1475], position: [0.5694, 0.4175], yaw: 0.6327, mass: 0.217}
  - {name: O9, shape: cylinder, radius: 0.0277, height: 0.1361, position: [0.5867, -0.3651], mass: 0.160}
  - {name: O10, shape: cylinder, radius: 0.0270, height: 0.1206, position: [0.5026, 0.4959], mass: 0.170}
relocation_zone:
  slots:
    - [0.1979, -0.7130]
    - [0.1979, 0.7130]
    - [0.0154, -0.7398]
    - [0.0154, 0.7398]
    - [-0.1681, -0.7206]
    - [-0.1681, 0.7206]
    - [-0.3412, -0.6566]
    - [-0.3412, 0.6566]
    - [-0.4930, -0.5518]
    - [-0.4930, 0.5518]
cameras:
  - {name: front, position: [1.55, -0.95, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.3, 0.0, 2.4], lookat: [0.3, 0.0, 0.7], fovy: 60}
