# The Franka Emika Panda with the Franka Hand as qtree reads it (mjcf/README.md, "An arm's
# description"). Joint limits come from the MJCF's ranges (Franka's "Limits for Panda").
name: panda
mjcf: panda.xml
joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
actuators: [panda_act_joint1, panda_act_joint2, panda_act_joint3, panda_act_joint4, panda_act_joint5,
            panda_act_joint6, panda_act_joint7]
links: [panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7]
hand: panda_hand
body_prefix: panda_
tool_site: panda_tcp
max_speed: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]   # rad/s, panda.md: joints 1-4, 5-7
home_key: home
# the side-grasp band scenes are held to (m from the base axis): the level tool reaches 0.51 ..
# 0.90 m radially at 7 to 15 cm up (qtree arm check), 3 cm kept off each end
reach: [0.55, 0.85]
# the approach taken best, off the bearing: radially joint 5 stays at its threshold (2.82 rad,
# its limit less the STPIK's margin) at every distance the map walks; 45 deg off, it stays near
# 2.0 rad and the band is 0.43 .. 0.88 m
approach_heading_deg: 45
fingers:
  actuators: [panda_act_fingers]
  body_prefix: panda_finger
  close: 0.04          # m: each finger's slide closed (the pads meet)
  hold_stiffness: 5000 # N/m: the drive holds where it stopped (5 times the servo's)
  min_width: 0.01    # m: the hand opens 0 .. 80 mm
  max_width: 0.075
