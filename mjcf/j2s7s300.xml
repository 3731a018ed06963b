<!-- Kinova Jaco2 7-DoF, spherical wrist, 3-finger hand (j2s7s300), for MuJoCo 2.2.2.
     Built for qtree from the published figures (see mjcf/README.md). Load alone with
     mujoco-compile, or see scene.xml for the arm on a floor. -->
<mujoco model="j2s7s300">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10" noslip_iterations="3"/>

  <default>
    <default class="j2s7s300">
      <joint axis="0 0 1" damping="20" armature="0.5"/>
      <position ctrllimited="true"/>
      <default class="visual">
        <geom contype="0" conaffinity="0" group="2" rgba="0.13 0.13 0.15 1" material="arm_mat"/>
      </default>
      <default class="ring">
        <geom contype="0" conaffinity="0" group="2" rgba="0.7 0.71 0.74 1" material="ring_mat"/>
      </default>
      <default class="collision">
        <geom group="3" rgba="0.6 0.6 0.65 0.4" condim="3"/>
      </default>
      <default class="wrist">
        <joint damping="7" armature="0.2"/>
      </default>
      <default class="finger">
        <joint range="0 1.51" damping="0.05" armature="0.001"/>
        <geom condim="4" friction="2 0.05 0.001" solref="0.005 1" rgba="0.42 0.42 0.45 1"/>
        <default class="finger_tip">
          <joint range="0 2"/>
        </default>
      </default>
    </default>
  </default>

  <asset>
    <!-- a dark arm with lighter joint rings (visual only) -->
    <material name="arm_mat" specular="0.35" shininess="0.4"/>
    <material name="ring_mat" specular="0.6" shininess="0.7"/>
  </asset>

  <worldbody>
    <body name="j2s7s300_base" childclass="j2s7s300">
      <inertial pos="0 0 0.1255" mass="0.46784" diaginertia="0.00095 0.00095 0.00037"/>
      <geom class="visual" type="cylinder" size="0.045 0.075" pos="0 0 0.075"/>
      <geom name="base_col" class="collision" type="cylinder" size="0.045 0.075" pos="0 0 0.075"/>
      <body name="j2s7s300_link_1" pos="0 0 0.15675" euler="0 3.14159265359 0">
        <inertial pos="0 0 -0.06" mass="0.7477" diaginertia="0.001276 0.001276 0.000757"/>
        <joint name="joint_1" range="-6.28318530718 6.28318530718"/>
        <geom class="visual" type="capsule" size="0.042" fromto="0 0 -0.01 0 0 -0.1"/>
        <geom class="ring" type="cylinder" size="0.048 0.012"/>
        <geom name="link_1_col" class="collision" type="capsule" size="0.045" fromto="0 0 -0.02 0 0 -0.1"/>
        <body name="j2s7s300_link_2" pos="0 0 -0.11875" euler="-1.57079632679 0 3.14159265359">
          <inertial pos="0 -0.1025 0" mass="0.8447" diaginertia="0.003296 0.000676 0.003296"/>
          <joint name="joint_2" range="0.8203 5.4629"/>
          <geom class="visual" type="capsule" size="0.038" fromto="0 0 0 0 -0.205 0"/>
          <geom class="ring" type="cylinder" size="0.044 0.012"/>
          <geom name="link_2_col" class="collision" type="capsule" size="0.04" fromto="0 -0.03 0 0 -0.18 0"/>
          <body name="j2s7s300_link_3" pos="0 -0.205 0" euler="-1.57079632679 0 0">
            <inertial pos="0 0 -0.1025" mass="0.8447" diaginertia="0.003296 0.003296 0.000676"/>
            <joint name="joint_3" range="-6.28318530718 6.28318530718"/>
            <geom class="visual" type="capsule" size="0.038" fromto="0 0 0 0 0 -0.205"/>
            <geom class="ring" type="cylinder" size="0.044 0.012"/>
            <geom name="link_3_col" class="collision" type="capsule" size="0.04" fromto="0 0 -0.03 0 0 -0.18"/>
            <body name="j2s7s300_link_4" pos="0 0 -0.205" euler="1.57079632679 0 3.14159265359">
              <inertial pos="0 0.1036 -0.0057" mass="0.6763" diaginertia="0.002636 0.000414 0.002636"/>
              <joint name="joint_4" range="0.5236 5.7596"/>
              <geom class="visual" type="capsule" size="0.033" fromto="0 0 0 0 0.2073 -0.0098"/>
              <geom class="ring" type="cylinder" size="0.039 0.012"/>
              <geom name="link_4_col" class="collision" type="capsule" size="0.035" fromto="0 0.03 -0.0017 0 0.18 -0.0099"/>
              <body name="j2s7s300_link_5" pos="0 0.2073 -0.0098" euler="-1.57079632679 0 3.14159265359">
                <inertial pos="0 0 -0.052" mass="0.463" diaginertia="0.000521 0.000521 0.000208"/>
                <joint name="joint_5" class="wrist" range="-6.28318530718 6.28318530718"/>
                <geom class="visual" type="capsule" size="0.03" fromto="0 0 0 0 0 -0.10375"/>
                <geom class="ring" type="cylinder" size="0.036 0.012"/>
                <geom name="link_5_col" class="collision" type="capsule" size="0.03" fromto="0 0 -0.01 0 0 -0.08"/>
                <body name="j2s7s300_link_6" pos="0 0 -0.10375" euler="1.57079632679 0 3.14159265359">
                  <inertial pos="0 0.052 0" mass="0.463" diaginertia="0.000521 0.000208 0.000521"/>
                  <joint name="joint_6" class="wrist" range="1.1345 5.1487"/>
                  <geom class="visual" type="capsule" size="0.03" fromto="0 0 0 0 0.10375 0"/>
                  <geom class="ring" type="cylinder" size="0.036 0.012"/>
                  <geom name="link_6_col" class="collision" type="capsule" size="0.03" fromto="0 0.025 0 0 0.08 0"/>
                  <body name="j2s7s300_link_7" pos="0 0.10375 0" euler="-1.57079632679 0 3.14159265359">
                    <inertial pos="0 0 -0.06" mass="0.99" diaginertia="0.001584 0.001584 0.000792"/>
                    <joint name="joint_7" class="wrist" range="-6.28318530718 6.28318530718"/>
                    <geom class="visual" type="cylinder" size="0.04 0.045" pos="0 0 -0.07"/>
                    <geom class="ring" type="cylinder" size="0.046 0.012"/>
                    <geom name="hand_col" class="collision" type="cylinder" size="0.04 0.04" pos="0 0 -0.075"/>
                    <site name="tcp" pos="0 0 -0.1775" euler="3.14159265359 0 1.57079632679" size="0.008" rgba="1 0.8 0 1" group="4"/>
                    <site name="ee" pos="0 0 -0.16" euler="3.14159265359 0 1.57079632679" size="0.006" rgba="0 0.8 1 1" group="4"/>
                    <body name="finger_1" pos="0.00279 0.03126 -0.11467" euler="-1.7048 0.6476 1.6732" childclass="finger">
                      <inertial pos="0.022 0 0" mass="0.01" diaginertia="1e-6 4e-6 4e-6"/>
                      <joint name="finger_joint_1"/>
                      <geom name="finger_1_col" type="capsule" size="0.009" fromto="0 0 0 0.044 -0.003 0"/>
                      <body name="finger_tip_1" pos="0.044 -0.003 0">
                        <inertial pos="0.02 0 0" mass="0.01" diaginertia="1e-6 3e-6 3e-6"/>
                        <joint name="finger_tip_joint_1" class="finger_tip"/>
                        <geom name="finger_tip_1_col" type="capsule" size="0.008" fromto="0 0 0 0.04 0 0"/>
                      </body>
                    </body>
                    <body name="finger_2" pos="0.02226 -0.02707 -0.11482" euler="-1.57079632679 0.6493 -1.3861" childclass="finger">
                      <inertial pos="0.022 0 0" mass="0.01" diaginertia="1e-6 4e-6 4e-6"/>
                      <joint name="finger_joint_2"/>
                      <geom name="finger_2_col" type="capsule" size="0.009" fromto="0 0 0 0.044 -0.003 0"/>
                      <body name="finger_tip_2" pos="0.044 -0.003 0">
                        <inertial pos="0.02 0 0" mass="0.01" diaginertia="1e-6 3e-6 3e-6"/>
                        <joint name="finger_tip_joint_2" class="finger_tip"/>
                        <geom name="finger_tip_2_col" type="capsule" size="0.008" fromto="0 0 0 0.04 0 0"/>
                      </body>
                    </body>
                    <body name="finger_3" pos="-0.02226 -0.02707 -0.11482" euler="-1.57079632679 0.6493 -1.7555" childclass="finger">
                      <inertial pos="0.022 0 0" mass="0.01" diaginertia="1e-6 4e-6 4e-6"/>
                      <joint name="finger_joint_3"/>
                      <geom name="finger_3_col" type="capsule" size="0.009" fromto="0 0 0 0.044 -0.003 0"/>
                      <body name="finger_tip_3" pos="0.044 -0.003 0">
                        <inertial pos="0.02 0 0" mass="0.01" diaginertia="1e-6 3e-6 3e-6"/>
                        <joint name="finger_tip_joint_3" class="finger_tip"/>
                        <geom name="finger_tip_3_col" type="capsule" size="0.008" fromto="0 0 0 0.04 0 0"/>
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
    <!-- the base is welded to the world, so MuJoCo's parent filter does not cover this pair -->
    <exclude body1="j2s7s300_base" body2="j2s7s300_link_1"/>
  </contact>

  <equality>
    <!-- each distal phalanx follows its proximal one (underactuated Kinova finger) -->
    <joint joint1="finger_tip_joint_1" joint2="finger_joint_1" polycoef="0 0.6 0 0 0"/>
    <joint joint1="finger_tip_joint_2" joint2="finger_joint_2" polycoef="0 0.6 0 0 0"/>
    <joint joint1="finger_tip_joint_3" joint2="finger_joint_3" polycoef="0 0.6 0 0 0"/>
  </equality>

  <actuator>
    <position name="act_joint_1" class="j2s7s300" joint="joint_1" kp="300" ctrlrange="-6.28318530718 6.28318530718" forcerange="-40 40"/>
    <position name="act_joint_2" class="j2s7s300" joint="joint_2" kp="300" ctrlrange="0.8203 5.4629" forcerange="-80 80"/>
    <position name="act_joint_3" class="j2s7s300" joint="joint_3" kp="300" ctrlrange="-6.28318530718 6.28318530718" forcerange="-40 40"/>
    <position name="act_joint_4" class="j2s7s300" joint="joint_4" kp="300" ctrlrange="0.5236 5.7596" forcerange="-40 40"/>
    <position name="act_joint_5" class="j2s7s300" joint="joint_5" kp="100" ctrlrange="-6.28318530718 6.28318530718" forcerange="-20 20"/>
    <position name="act_joint_6" class="j2s7s300" joint="joint_6" kp="100" ctrlrange="1.1345 5.1487" forcerange="-20 20"/>
    <position name="act_joint_7" class="j2s7s300" joint="joint_7" kp="100" ctrlrange="-6.28318530718 6.28318530718" forcerange="-20 20"/>
    <position name="act_finger_1" class="j2s7s300" joint="finger_joint_1" kp="10" ctrlrange="0 1.51" forcerange="-2.4 2.4"/>
    <position name="act_finger_2" class="j2s7s300" joint="finger_joint_2" kp="10" ctrlrange="0 1.51" forcerange="-2.4 2.4"/>
    <position name="act_finger_3" class="j2s7s300" joint="finger_joint_3" kp="10" ctrlrange="0 1.51" forcerange="-2.4 2.4"/>
  </actuator>

  <keyframe>
    <key name="home" qpos="3.902 4.18 -1.117 0.879 -0.029 1.775 -2.249 0 0 0 0 0 0"
         ctrl="3.902 4.18 -1.117 0.879 -0.029 1.775 -2.249 0 0 0"/>
  </keyframe>
</mujoco>
