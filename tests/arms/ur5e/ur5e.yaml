# A 6-joint arm from the UR5e's published figures with a parallel gripper, described from
# mjcf/README.md ("Your own arm") alone: the test of an arm qtree does not bundle.
name: ur5e
mjcf: ur5e.xml
joints: [ur_joint1, ur_joint2, ur_joint3, ur_joint4, ur_joint5, ur_joint6]
actuators: [ur_act_joint1, ur_act_joint2, ur_act_joint3, ur_act_joint4, ur_act_joint5, ur_act_joint6]
links: [ur_link1, ur_link2, ur_link3, ur_link4, ur_link5, ur_link6]
hand: ur_hand
body_prefix: ur_
tool_site: ur_tcp
max_speed_deg: [180, 180, 180, 180, 180, 180]
home_key: home
reach: [0.50, 0.95]
fingers:
  actuators: [ur_act_fingers]
  body_prefix: ur_finger
  close: 0.035
  hold_stiffness: 5000
  min_width: 0.01
  max_width: 0.065
