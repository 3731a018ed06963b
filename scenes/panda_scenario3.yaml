# Scenario 3's table (scenes/scenario3.yaml) laid for the Franka Panda (mjcf/panda.yaml): the
# same 15 obstacles, slots and p_t,f, but the bottle O15, free from the start, moved in from 0.86
# to 0.84 m along its bearing, inside the Panda's side-grasp band (0.55 .. 0.85 m).
# Measured with the motion layer, physics on: see scenes/README.md (the Panda's rows).
name: panda_scenario3
table:
  size: [2, 2]
  center: [0, 0]
  height: 0.7
robot:
  arm: panda
  base: [0.0, 0.0]
target:
  name: target
  shape: cylinder
  radius: 0.03
  height: 0.14
  position: [0.7008, 0.0857]
  place: [0.4663, -0.4383]
  mass: 0.2
  color: [0.15, 0.75, 0.2, 1]
obstacles:
  - {name: O1, shape: box, size: [0.0497, 0.0497, 0.1270], position: [0.6608, 0.4787], yaw: 0.6270, mass: 0.295}
  - {name: O2, shape: cylinder, radius: 0.0294, height: 0.1396, position: [0.5585, -0.4069], mass: 0.179}
  - {name: O3, shape: cylinder, radius: 0.0328, height: 0.1443, position: [0.3828, 0.5932], mass: 0.249}
  - {name: O4, shape: box, size: [0.0496, 0.0496, 0.1544], position: [0.7595, 0.2983], yaw: 0.3743, mass: 0.245}
  - {name: O5, shape: cylinder, radius: 0.0277, height: 0.1361, position: [0.6319, -0.3150], mass: 0.160}
  - {name: O6, shape: cylinder, radius: 0.0270, height: 0.1206, position: [0.5374, 0.4579], mass: 0.170}
  - {name: O7, shape: cylinder, radius: 0.0317, height: 0.1245, position: [0.6958, -0.1197], mass: 0.183}
  - {name: O8, shape: cylinder, radius: 0.0316, height: 0.1662, position: [0.4651, 0.5312], mass: 0.262}
  - {name: O9, shape: cylinder, radius: 0.0323, height: 0.1219, position: [0.6809, 0.1867], mass: 0.189}
  - {name: O10, shape: cylinder, radius: 0.0326, height: 0.1699, position: [0.6465, 0.2838], mass: 0.281}
  - {name: O11, shape: cylinder, radius: 0.0286, height: 0.1602, position: [0.6710, -0.2197], mass: 0.193}
  - {name: O12, shape: cylinder, radius: 0.0279, height: 0.1381, position: [0.7159, 0.3917], mass: 0.224}
  - {name: O13, shape: box, size: [0.0451, 0.0451, 0.1475], position: [0.5983, 0.3748], yaw: 0.5597, mass: 0.217}
  - {name: O14, shape: cylinder, radius: 0.0325, height: 0.1211, position: [0.7058, -0.0172], mass: 0.221}
  - {name: O15, shape: mesh, mesh: ../assets/bottle.obj, position: [0.4819, -0.6881], mass: 0.300}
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
    - [-0.6142, -0.4127]
    - [-0.6142, 0.4127]
cameras:
  - {name: front, position: [1.55, -0.95, 1.55], lookat: [0.5, 0.0, 0.75], fovy: 45}
  - {name: top, position: [0.3, 0.0, 2.4], lookat: [0.3, 0.0, 0.7], fovy: 60}
