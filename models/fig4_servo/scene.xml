<mujoco model="fig4_servo in a water tank">
  <!-- The water tank around models/fig4_servo/fish.xml, which carries its own water (the hcm.water
       plugin: load it with `import hcm_swim` first). -->
  <include file="fish.xml"/>
  <visual>
    <headlight ambient="0.35 0.35 0.4" diffuse="0.5 0.5 0.5"/>
    <global offwidth="1280" offheight="720"/>
  </visual>
  <!-- The tank (visual only: no contact, no mass), its light and the cameras; the fish file is
       the robot alone. -->
  <worldbody>
    <geom name="tank_floor" type="plane" size="3 3 0.01" pos="0 0 -0.12" rgba="0.75 0.8 0.85 1" contype="0" conaffinity="0"/>
    <geom name="water_surface" type="box" size="3 3 0.0005" pos="0 0 0.07" rgba="0.4 0.65 0.9 0.12" contype="0" conaffinity="0"/>
    <light name="tank_light" pos="0 0 1" dir="0 0 -1" directional="true"/>
    <camera name="follow" mode="trackcom" pos="0.05 -0.45 0.25" xyaxes="1 0 0 0 0.5 0.87"/>
    <camera name="top" mode="trackcom" pos="0.05 0 0.6" xyaxes="1 0 0 0 1 0"/>
  </worldbody>
</mujoco>
