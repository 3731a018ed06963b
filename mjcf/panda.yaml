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
reach: [0.55, 0.85]    # m from the base axis: the side-grasp band scenes are held to (qtree arm check maps it)
fingers:
  actuators: [panda_act_fingers]
  body_prefix: panda_finger
  min_width: 0.01    # m: the hand opens 0 .. 80 mm
  max_width: 0.075
