<!-- Franka Emika Panda 7-DoF with the Franka Hand, for MuJoCo 2.2.2.
     Built for qtree from the published figures in shared/reference/panda.md (Franka's modified
     DH table, limits and hand geometry; see mjcf/README.md). Load alone with mujoco-compile. -->
<mujoco model="panda">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10" noslip_iterations="3"/>

  <default>
    <default class="panda">
      <joint axis="0 0 1" damping="100" armature="0.5"/>
      <position ctrllimited="true"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" rgba="0.92 0.92 0.93 1" material="panda_mat"/>
      </default>
      <default class="collision">
        <geom group="3" rgba="0.6 0.6 0.65 0.4" condim="3"/>
      </default>
      <default class="wrist">
        <joint damping="35" armature="0.2"/>
      </default>
      <default class="finger">
        <joint type="slide" axis="0 1 0" range="0 0.04" damping="5" armature="0.01"/>
        <geom condim="4" friction="2 0.05 0.001" solref="0.005 1" rgba="0.2 0.2 0.22 1"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="panda_mat" specular="0.4" shininess="0.5"/>
  </asset>

  <worldbody>
    <!-- each link's frame is the modified DH frame of its joint: pos (a, -d sin alpha, d cos alpha)
         and a turn of alpha about x from the link before; the joint turns about its z -->
    <body name="panda_link0" childclass="panda">
      <inertial pos="0 0 0.08" mass="0.63" diaginertia="0.0026 0.0026 0.0011"/>
      <geom class="visual" type="cylinder" size="0.06 0.08" pos="0 0 0.08"/>
      <geom name="panda_base_col" class="collision" type="cylinder" size="0.06 0.08" pos="0 0 0.08"/>
      <body name="panda_link1" pos="0 0 0.333">
        <inertial pos="0 0 -0.08" mass="4.97" diaginertia="0.0278 0.0278 0.0089"/>
        <joint name="panda_joint1" range="-2.8973 2.8973"/>
        <geom class="visual" type="capsule" size="0.055" fromto="0 0 -0.17 0 0 0"/>
        <geom name="panda_link1_col" class="collision" type="capsule" size="0.06" fromto="0 0 -0.15 0 0 0"/>
        <body name="panda_link2" quat="0.70710678118655 -0.70710678118655 0 0">
          <inertial pos="0 -0.08 0" mass="0.65" diaginertia="0.0040 0.0010 0.0040"/>
          <joint name="panda_joint2" range="-1.7628 1.7628"/>
          <geom class="visual" type="capsule" size="0.055" fromto="0 0 0 0 -0.2 0"/>
          <geom name="panda_link2_col" class="collision" type="capsule" size="0.06" fromto="0 -0.04 0 0 -0.2 0"/>
          <body name="panda_link3" pos="0 -0.316 0" quat="0.70710678118655 0.70710678118655 0 0">
            <inertial pos="0.04 0 -0.06" mass="3.23" diaginertia="0.0150 0.0150 0.0050"/>
            <joint name="panda_joint3" range="-2.8973 2.8973"/>
            <geom class="visual" type="capsule" size="0.055" fromto="0 0 -0.13 0 0 0"/>
            <geom name="panda_link3_col" class="collision" type="capsule" size="0.06" fromto="0 0 -0.13 0 0 -0.02"/>
            <geom name="panda_elbow_col" class="collision" type="capsule" size="0.055" fromto="0.02 0 0 0.0825 0 0"/>
            <body name="panda_link4" pos="0.0825 0 0" quat="0.70710678118655 0.70710678118655 0 0">
              <inertial pos="-0.04 0.06 0" mass="3.59" diaginertia="0.0150 0.0050 0.0150"/>
              <joint name="panda_joint4" range="-3.0718 -0.0698"/>
              <geom class="visual" type="capsule" size="0.055" fromto="0 0 0 -0.0825 0.12 0"/>
              <geom name="panda_link4_col" class="collision" type="capsule" size="0.055" fromto="-0.01 0.03 0 -0.0825 0.12 0"/>
              <body name="panda_link5" pos="-0.0825 0.384 0" quat="0.70710678118655 -0.70710678118655 0 0">
                <inertial pos="0 0.02 -0.12" mass="1.23" diaginertia="0.0080 0.0080 0.0015"/>
                <joint name="panda_joint5" class="wrist" range="-2.8973 2.8973"/>
                <geom class="visual" type="capsule" size="0.05" fromto="0 0 -0.26 0 0 -0.04"/>
                <geom name="panda_link5_col" class="collision" type="capsule" size="0.05" fromto="0 0 -0.24 0 0 -0.05"/>
                <body name="panda_link6" quat="0.70710678118655 0.70710678118655 0 0">
                  <inertial pos="0.05 0 0" mass="1.67" diaginertia="0.0020 0.0040 0.0040"/>
                  <joint name="panda_joint6" class="wrist" range="-0.0175 3.7525"/>
                  <geom class="visual" type="capsule" size="0.045" fromto="0 0 0 0.088 0 0"/>
                  <geom name="panda_link6_col" class="collision" type="capsule" size="0.045" fromto="0.02 0 -0.01 0.088 0 -0.01"/>
                  <body name="panda_link7" pos="0.088 0 0" quat="0.70710678118655 0.70710678118655 0 0">
                    <inertial pos="0 0 0.06" mass="0.74" diaginertia="0.0010 0.0010 0.0008"/>
                    <joint name="panda_joint7" class="wrist" range="-2.8973 2.8973"/>
                    <geom class="visual" type="cylinder" size="0.04 0.04" pos="0 0 0.06"/>
                    <geom name="panda_link7_col" class="collision" type="capsule" size="0.04" fromto="0 0 0.02 0 0 0.09"/>
                    <!-- the flange 0.107 m along z; the hand on it turned -pi/4 about z -->
                    <body name="panda_hand" pos="0 0 0.107" quat="0.92387953251129 0 0 -0.38268343236509">
                      <inertial pos="0 0 0.03" mass="0.73" diaginertia="0.0025 0.0004 0.0025"/>
                      <geom class="visual" type="box" size="0.025 0.1 0.03" pos="0 0 0.03"/>
                      <geom name="panda_hand_col" class="collision" type="capsule" size="0.03" fromto="0 -0.075 0.03 0 0.075 0.03"/>
                      <!-- the tool centre between the fingertips: z the approach, x the fingers' closing line -->
                      <site name="panda_tcp" pos="0 0 0.1034" quat="0.70710678118655 0 0 0.70710678118655" size="0.008" rgba="1 0.8 0 1" group="4"/>
                      <!-- two fingers 0.0584 m out, each sliding 0 .. 0.04 m inward along the hand's y
                           from open: the pads' inner faces 0.08 - 2 q apart (80 .. 0 mm), 0 open as
                           the Jaco2's fingers -->
                      <body name="panda_finger_left" pos="0 0 0.0584" childclass="finger">
                        <inertial pos="0 0.05 0.025" mass="0.015" diaginertia="2e-6 2e-6 1e-6"/>
                        <joint name="panda_finger_joint1" axis="0 -1 0"/>
                        <geom name="panda_finger_left_col" type="capsule" size="0.01" fromto="0 0.05 0.008 0 0.05 0.045"/>
                      </body>
                      <body name="panda_finger_right" pos="0 0 0.0584" childclass="finger">
                        <inertial pos="0 -0.05 0.025" mass="0.015" diaginertia="2e-6 2e-6 1e-6"/>
                        <joint name="panda_finger_joint2"/>
                        <geom name="panda_finger_right_col" type="capsule" size="0.01" fromto="0 -0.05 0.008 0 -0.05 0.045"/>
                      </body>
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
    <!-- the base is welded to the world: MuJoCo's parent filter does not cover it -->
    <exclude body1="panda_link0" body2="panda_link1"/>
    <exclude body1="panda_finger_left" body2="panda_finger_right"/>
  </contact>

  <equality>
    <!-- one drive for both fingers, as the hand's single motor moves them -->
    <joint name="panda_fingers_coupled" joint1="panda_finger_joint2" joint2="panda_finger_joint1" polycoef="0 1 0 0 0"/>
  </equality>

  <actuator>
    <position name="panda_act_joint1" class="panda" joint="panda_joint1" kp="1500" ctrlrange="-2.8973 2.8973" forcerange="-87 87"/>
    <position name="panda_act_joint2" class="panda" joint="panda_joint2" kp="1500" ctrlrange="-1.7628 1.7628" forcerange="-87 87"/>
    <position name="panda_act_joint3" class="panda" joint="panda_joint3" kp="1500" ctrlrange="-2.8973 2.8973" forcerange="-87 87"/>
    <position name="panda_act_joint4" class="panda" joint="panda_joint4" kp="1500" ctrlrange="-3.0718 -0.0698" forcerange="-87 87"/>
    <position name="panda_act_joint5" class="panda" joint="panda_joint5" kp="500" ctrlrange="-2.8973 2.8973" forcerange="-12 12"/>
    <position name="panda_act_joint6" class="panda" joint="panda_joint6" kp="500" ctrlrange="-0.0175 3.7525" forcerange="-12 12"/>
    <position name="panda_act_joint7" class="panda" joint="panda_joint7" kp="500" ctrlrange="-2.8973 2.8973" forcerange="-12 12"/>
    <!-- the hand: 70 N continuous grasp force (third-party datasheet figure) -->
    <position name="panda_act_fingers" class="panda" joint="panda_finger_joint1" kp="1000" ctrlrange="0 0.04" forcerange="-70 70"/>
  </actuator>

  <keyframe>
    <key name="home" qpos="-0.3709 0.4537 -0.1048 -2.2048 1.1706 1.3228 1.2093 0 0"
         ctrl="-0.3709 0.4537 -0.1048 -2.2048 1.1706 1.3228 1.2093 0"/>
  </keyframe>
</mujoco>
