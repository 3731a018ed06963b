<!-- The Jaco2 alone on a floor, for viewing the model with stock MuJoCo tools. -->
<mujoco model="j2s7s300 scene">
  <include file="j2s7s300.xml"/>
  <visual>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="2 2 0.05" rgba="0.8 0.8 0.8 1"/>
  </worldbody>
</mujoco>
