# A fragile move (tests/api/plan_test.cc, RobustPlan.*): the box B stands before the target with
# the bottle N 11 cm to its side, and a pose known to 8 mm (uncertainty). In the file's world the
# optimum is B, then the target; in perturbed worlds the fingers' way past N to B closes now
# and then (B is refused, occluded, in 1 of the first 6 worlds; the target in 2 of 5). With
# qtree plan --robust 6 --min-success 0.9 B first is refused as fragile and the plan is
# N -> B -> target, proven, every move holding in all 6 worlds.
name: fragile
table:
  size: [1.1, 1.7]
  center: [0.45, 0.0]
  height: 0.7
robot:
  base: [0.0, 0.0]
target:
  name: target
  shape: cylinder
  radius: 0.03
  height: 0.14
  position: [0.78, 0.0]
  place: [0.58, -0.42]
  mass: 0.2
obstacles:
  - {name: B, shape: box, size: [0.05, 0.05, 0.15], position: [0.67, 0.0], mass: 0.3}
  - {name: N, shape: cylinder, radius: 0.03, height: 0.15, position: [0.67, 0.11], mass: 0.2}
relocation_zone:
  slots: [[0.46, 0.55], [0.36, 0.62], [0.2, 0.7], [0.0, 0.74], [0.2, -0.7], [0.0, -0.74]]
uncertainty:
  position_mm: 8
