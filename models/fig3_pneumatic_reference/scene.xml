<mujoco model="fig3_pneumatic_reference in a water tank">
  <!-- The water tank around models/fig3_pneumatic_reference/fish.xml. MuJoCo does not apply hcm-swim's water
       forces (hcm_swim/fluid.py): in the viewer the fish moves as in air. -->
  <include file="fish.xml"/>
  <visual>
    <headlight ambient="0.35 0.35 0.4" diffuse="0.5 0.5 0.5"/>
    <global offwidth="1280" offheight="720"/>
  </visual>
  <asset>
    <texture name="tank_floor" type="2d" builtin="checker" rgb1="0.75 0.8 0.85" rgb2="0.6 0.65 0.7"
             width="256" height="256"/>
    <material name="tank_floor" texture="tank_floor" texrepeat="20 20"/>
  </asset>
  <worldbody>
    <camera name="follow" mode="trackcom" pos="0.05 -0.45 0.25" xyaxes="1 0 0 0 0.5 0.87"/>
    <camera name="top" mode="trackcom" pos="0.05 0 0.6" xyaxes="1 0 0 0 1 0"/>
    <geom name="tank_floor" type="plane" size="2 2 0.01" pos="0 0 -0.15" material="tank_floor"
          contype="0" conaffinity="0"/>
    <geom name="water_surface" type="box" size="2 2 0.0005" pos="0 0 0.08" rgba="0.3 0.55 0.85 0.15"
          contype="0" conaffinity="0"/>
  </worldbody>
</mujoco>
