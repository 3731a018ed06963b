# A kitchen shelf: nine obstacles and a glass, four of them the household meshes of assets/
# (tools/make_meshes.py): two cans, a can written as a scan would be (scan_can.stl: an open,
# noisy triangle soup) and a bottle. Laid out by `qtree scene generate --obstacles 9 --level 4
# --seed 3`, its cylinders O1, O3, O4 and O8 then made those meshes and every object renamed.
# Coloured as their labels would be. `qtree scene analyze scenes/kitchen.yaml`: see scenes/README.md
# for the counts.
name: kitchen
table:
  size: [2, 2]
  center: [0, 0]
  height: 0.7
robot:
  base: [0, 0]
target:
  name: glass
  shape: cylinder
  radius: 0.03
  height: 0.14
  position: [0.724406, 0.0327079]
  mass: 0.2
  friction: 1
  place: [0.553433, -0.321421]
obstacles:
- name: soup
  shape: mesh
  mesh: ../assets/can.obj
  position: [0.685838, 0.235502]
  color: [0.75, 0.12, 0.1, 1]
  mass: 0.24596
- name: coffee
  shape: box
  size: [0.0495507, 0.0495507, 0.124887]
  position: [0.799518, 0.241323]
  color: [0.4, 0.25, 0.12, 1]
  yaw: 0.29314
  mass: 0.165089
  friction: 1
- name: mustard
  shape: mesh
  mesh: ../assets/scan_can.stl
  position: [0.645334, 0.330723]
  color: [0.95, 0.78, 0.1, 1]
  mass: 0.245726
- name: tea
  shape: mesh
  mesh: ../assets/bottle.obj
  position: [0.712375, 0.135484]
  color: [0.3, 0.48, 0.55, 1]
  mass: 0.204637
- name: oats
  shape: box
  size: [0.0539903, 0.0539903, 0.141595]
  position: [0.763529, 0.338364]
  color: [0.85, 0.7, 0.45, 1]
  yaw: 0.41715
  mass: 0.265389
  friction: 1
- name: beans
  shape: box
  size: [0.0499356, 0.0499356, 0.159625]
  position: [0.652967, -0.279176]
  color: [0.55, 0.3, 0.6, 1]
  yaw: -0.404029
  mass: 0.207097
  friction: 1
- name: juice
  shape: box
  size: [0.0511023, 0.0511023, 0.149144]
  position: [0.59169, 0.419211]
  color: [0.93, 0.88, 0.62, 1]
  yaw: 0.616406
  mass: 0.267489
  friction: 1
- name: salt
  shape: mesh
  mesh: ../assets/can.obj
  position: [0.721686, -0.0707345]
  color: [0.25, 0.45, 0.85, 1]
  mass: 0.260587
- name: jam
  shape: cylinder
  radius: 0.0304087
  height: 0.125629
  position: [0.70427, -0.172736]
  color: [0.6, 0.1, 0.3, 1]
  mass: 0.286961
  friction: 1
relocation_zone:
  slots:
  - [0.197949, -0.713033]
  - [0.197949, 0.713033]
  - [0.0153882, -0.73984]
  - [0.0153882, 0.73984]
  - [-0.16813, -0.720647]
  - [-0.16813, 0.720647]
  - [-0.341194, -0.656648]
  - [-0.341194, 0.656648]
  - [-0.493044, -0.551822]
