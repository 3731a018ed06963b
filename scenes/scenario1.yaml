# Scenario 1 (after the paper's Sect. 4): 5 obstacles around a green target cylinder.
# O1 stands in front of the target; O4 and O5 flank it; O2 and O3 flank O1.
# Side grasps only, every object inside the arm's side-grasp band (0.62 .. 0.80 m from the base).
# The structure claimed here is the design intent; `qtree scene analyze` measures it (see README).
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
  position: [0.780, 0.000]
  place: [0.553, -0.395]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: cylinder, radius: 0.03, height: 0.15, position: [0.685, 0.000], mass: 0.2}
  - {name: O2, shape: box, size: [0.05, 0.05, 0.15], position: [0.693, 0.098], mass: 0.3}
  - {name: O3, shape: cylinder, radius: 0.03, height: 0.15, position: [0.693, -0.098], mass: 0.2}
  - {name: O4, shape: cylinder, radius: 0.03, height: 0.15, position: [0.774, 0.097], mass: 0.2}
  - {name: O5, shape: cylinder, radius: 0.03, height: 0.15, position: [0.774, -0.097], mass: 0.2}
relocation_zone:
  slots:
    - [0.483, 0.478]
    - [0.483, -0.478]
    - [0.423, 0.533]
    - [0.423, -0.533]
    - [0.356, 0.579]
cameras:
  - {name: front, position: [1.55, -0.95, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.5, 0.0, 2.3], lookat: [0.5, 0.0, 0.7], fovy: 45}
