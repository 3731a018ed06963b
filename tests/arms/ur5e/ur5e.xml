<!-- A 6-joint arm written for qtree's tests the way mjcf/README.md ("Your own arm") tells a user
     to: the UR5e's published standard DH table (d1 0.1625, a2 -0.425, a3 -0.3922, d4 0.1333,
     d5 0.0997, d6 0.0996; alpha pi/2, 0, 0, pi/2, -pi/2, 0), its joint ranges (+-360 deg; the
     elbow +-180 deg), link masses and rated torques, with a parallel gripper of qtree's own
     (0 .. 70 mm, 0.15 m from the flange to the tool centre). Capsule collision geometry. -->
<mujoco model="ur5e">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10" noslip_iterations="3"/>

  <default>
    <default class="ur">
      <joint axis="0 0 1" damping="100" armature="0.5"/>
      <position ctrllimited="true"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" rgba="0.55 0.65 0.75 1"/>
      </default>
      <default class="collision">
        <geom group="3" rgba="0.6 0.6 0.65 0.4" condim="3"/>
      </default>
      <default class="wrist">
        <joint damping="10" armature="0.2"/>
      </default>
      <default class="finger">
        <joint type="slide" range="0 0.035" damping="5" armature="0.01"/>
        <geom condim="4" friction="2 0.05 0.001" solref="0.005 1" rgba="0.2 0.2 0.22 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- standard DH: link i's body is frame i-1, its joint about z; its child at (a, 0, d)
         turned alpha about x -->
    <body name="ur_base" childclass="ur">
      <inertial pos="0 0 0.04" mass="4.0" diaginertia="0.0061 0.0061 0.0056"/>
      <geom class="visual" type="cylinder" size="0.075 0.045" pos="0 0 0.045"/>
      <geom name="ur_base_col" class="collision" type="cylinder" size="0.075 0.045" pos="0 0 0.045"/>
      <body name="ur_link1">
        <inertial pos="0 0 0.12" mass="3.761" diaginertia="0.0103 0.0103 0.0067"/>
        <joint name="ur_joint1" range="-6.2832 6.2832"/>
        <geom class="visual" type="capsule" size="0.06" fromto="0 0 0.09 0 0 0.2"/>
        <geom name="ur_link1_col" class="collision" type="capsule" size="0.06" fromto="0 0 0.1 0 0 0.17"/>
        <body name="ur_link2" pos="0 0 0.1625" quat="0.70710678118655 0.70710678118655 0 0">
          <inertial pos="-0.2125 0 0.138" mass="8.058" diaginertia="0.0151 0.1339 0.1339"/>
          <joint name="ur_joint2" range="-6.2832 6.2832"/>
          <geom class="visual" type="capsule" size="0.055" fromto="0 0 0.138 -0.425 0 0.138"/>
          <geom name="ur_link2_col" class="collision" type="capsule" size="0.055" fromto="-0.05 0 0.138 -0.375 0 0.138"/>
          <body name="ur_link3" pos="-0.425 0 0">
            <inertial pos="-0.196 0 0.007" mass="2.846" diaginertia="0.0041 0.0392 0.0392"/>
            <joint name="ur_joint3" range="-3.1416 3.1416"/>
            <geom class="visual" type="capsule" size="0.045" fromto="0 0 0.007 -0.3922 0 0.007"/>
            <geom name="ur_link3_col" class="collision" type="capsule" size="0.045" fromto="-0.05 0 0.007 -0.35 0 0.007"/>
            <body name="ur_link4" pos="-0.3922 0 0">
              <inertial pos="0 0 0.1" mass="1.37" diaginertia="0.0020 0.0020 0.0014"/>
              <joint name="ur_joint4" class="wrist" range="-6.2832 6.2832"/>
              <geom class="visual" type="capsule" size="0.04" fromto="0 0 0.03 0 0 0.12"/>
              <geom name="ur_link4_col" class="collision" type="capsule" size="0.038" fromto="0 0 0.04 0 0 0.09"/>
              <body name="ur_link5" pos="0 0 0.1333" quat="0.70710678118655 0.70710678118655 0 0">
                <inertial pos="0 0 0.05" mass="1.3" diaginertia="0.0019 0.0019 0.0013"/>
                <joint name="ur_joint5" class="wrist" range="-6.2832 6.2832"/>
                <geom class="visual" type="capsule" size="0.04" fromto="0 0 0.01 0 0 0.08"/>
                <geom name="ur_link5_col" class="collision" type="capsule" size="0.038" fromto="0 0 0.02 0 0 0.06"/>
                <body name="ur_link6" pos="0 0 0.0997" quat="0.70710678118655 -0.70710678118655 0 0">
                  <inertial pos="0 0 0.07" mass="0.365" diaginertia="0.0002 0.0002 0.0002"/>
                  <joint name="ur_joint6" class="wrist" range="-6.2832 6.2832"/>
                  <geom class="visual" type="cylinder" size="0.038 0.02" pos="0 0 0.08"/>
                  <geom name="ur_link6_col" class="collision" type="capsule" size="0.035" fromto="0 0 0.03 0 0 0.08"/>
                  <!-- the gripper on the flange (0.0996 m along z): body along z, fingers closing
                       along x, the tool centre between the fingertips 0.15 m from the flange -->
                  <body name="ur_hand" pos="0 0 0.0996">
                    <inertial pos="0 0 0.04" mass="0.9" diaginertia="0.0015 0.0015 0.0008"/>
                    <geom class="visual" type="box" size="0.055 0.02 0.04" pos="0 0 0.04"/>
                    <geom name="ur_hand_col" class="collision" type="capsule" size="0.03" fromto="-0.045 0 0.045 0.045 0 0.045"/>
                    <site name="ur_tcp" pos="0 0 0.15" size="0.008" rgba="1 0.8 0 1" group="4"/>
                    <body name="ur_finger_left" pos="0 0 0.09" childclass="finger">
                      <inertial pos="0.0425 0 0.04" mass="0.03" diaginertia="4e-6 4e-6 2e-6"/>
                      <joint name="ur_finger_joint1" axis="-1 0 0"/>
                      <geom name="ur_finger_left_col" type="capsule" size="0.0075" fromto="0.0425 0 0.04 0.0425 0 0.075"/>
                    </body>
                    <body name="ur_finger_right" pos="0 0 0.09" childclass="finger">
                      <inertial pos="-0.0425 0 0.04" mass="0.03" diaginertia="4e-6 4e-6 2e-6"/>
                      <joint name="ur_finger_joint2" axis="1 0 0"/>
                      <geom name="ur_finger_right_col" type="capsule" size="0.0075" fromto="-0.0425 0 0.04 -0.0425 0 0.075"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="ur_base" body2="ur_link1"/>
    <exclude body1="ur_finger_left" body2="ur_finger_right"/>
  </contact>

  <equality>
    <joint name="ur_fingers_coupled" joint1="ur_finger_joint2" joint2="ur_finger_joint1" polycoef="0 1 0 0 0"/>
  </equality>

  <actuator>
    <position name="ur_act_joint1" class="ur" joint="ur_joint1" kp="1500" ctrlrange="-6.2832 6.2832" forcerange="-150 150"/>
    <position name="ur_act_joint2" class="ur" joint="ur_joint2" kp="1500" ctrlrange="-6.2832 6.2832" forcerange="-150 150"/>
    <position name="ur_act_joint3" class="ur" joint="ur_joint3" kp="1500" ctrlrange="-3.1416 3.1416" forcerange="-150 150"/>
    <position name="ur_act_joint4" class="ur" joint="ur_joint4" kp="500" ctrlrange="-6.2832 6.2832" forcerange="-28 28"/>
    <position name="ur_act_joint5" class="ur" joint="ur_joint5" kp="500" ctrlrange="-6.2832 6.2832" forcerange="-28 28"/>
    <position name="ur_act_joint6" class="ur" joint="ur_joint6" kp="500" ctrlrange="-6.2832 6.2832" forcerange="-28 28"/>
    <position name="ur_act_fingers" class="ur" joint="ur_finger_joint1" kp="1000" ctrlrange="0 0.035" forcerange="-70 70"/>
  </actuator>

  <keyframe>
    <key name="home" qpos="3.2310 -1.2003 1.7586 -0.5555 2.4427 0.0047 0 0" ctrl="3.2310 -1.2003 1.7586 -0.5555 2.4427 0.0047 0"/>
  </keyframe>
</mujoco>
