# The Kinova Jaco2 j2s7s300 as qtree reads it: the chain, the tool, the hand and the published
# figures its MJCF does not hold (mjcf/README.md, "An arm's description"). Joint limits come from
# the MJCF's joint ranges.
name: jaco2
mjcf: j2s7s300.xml
joints: [joint_1, joint_2, joint_3, joint_4, joint_5, joint_6, joint_7]   # base to hand
actuators: [act_joint_1, act_joint_2, act_joint_3, act_joint_4, act_joint_5, act_joint_6, act_joint_7]
links: [j2s7s300_link_1, j2s7s300_link_2, j2s7s300_link_3, j2s7s300_link_4, j2s7s300_link_5,
        j2s7s300_link_6, j2s7s300_link_7]                                 # the body each joint turns
hand: j2s7s300_link_7
body_prefix: j2s7s300
tool_site: tcp
max_speed_deg: [36, 36, 36, 36, 48, 48, 48]   # jaco2.md: joints 1-4, 5-7
home_key: home
# the side-grasp band scenes are held to (m from the base axis): a lone 6 cm cylinder is relocated
# in physics at every bearing from -150 to +150 deg from 0.50 to 0.95 m and at none at 0.45 or
# 1.00 m (qtree_bench_workspace --wide); the level tool reaches 0.48 .. 0.97 m (qtree arm check)
reach: [0.50, 0.95]
fingers:
  actuators: [act_finger_1, act_finger_2, act_finger_3]
  body_prefix: finger
  close: 1.3           # rad: the drives' target closed
  hold_stiffness: 100  # N m/rad: each finger holds where it stopped (non-backdrivable drives)
  hold_first: finger_1 # the single finger, facing the pair, is held at its first touch
  min_width: 0.015   # m: across the fingers, the narrowest and widest a grip holds by friction
  max_width: 0.10
# the planner's volume of the hand and wrist (OMPL's paths keep it clear; the STPIK check sees
# every capsule): the hand's 4 cm capsule, 5 mm wider, reaching 2 cm ahead of the tool centre
# (where the closed fingers reach) and back to 0.16 m; the wrist (link 6, 3 cm) out to 0.30 m.
# The fingers open (10 cm across) are left to the check
planner_hand: {radius: 0.045, front: 0.02, grasp_reach: 0.02, back: 0.16, wrist_radius: 0.045, wrist_back: 0.30}
