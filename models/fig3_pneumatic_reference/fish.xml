<mujoco model="fig3_pneumatic_reference">
  <compiler angle="radian"/>

  <option timestep="0.001" integrator="discrete" iterations="30">
    <flag contact="disable"/>
  </option>

  <size nkey="1"/>

  <visual>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.55 0.55 0.55"/>
  </visual>

  <worldbody>
    <geom name="tank_floor" size="3 3 0.01" pos="0 0 -0.12" type="plane" contype="0" conaffinity="0" rgba="0.75 0.8 0.85 1"/>
    <geom name="water_surface" size="3 3 0.0005" pos="0 0 0.07" type="box" contype="0" conaffinity="0" rgba="0.4 0.65 0.9 0.12"/>
    <light name="top" pos="0.05 -0.3 0.3" dir="0.259161 0.431934 -0.863868" type="directional"/>
    <body name="head">
      <inertial pos="-0.03 0 0" mass="0.0407017" diaginertia="8.75901e-06 1.28292e-05 1.05825e-05"/>
      <joint name="head_x" type="slide" axis="1 0 0"/>
      <joint name="head_y" type="slide" axis="0 1 0"/>
      <joint name="head_yaw"/>
      <geom name="head" size="0.03 0.02 0.026" pos="-0.03 0 0" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.8 1" mass="0"/>
      <body name="core">
        <body name="strip_2" pos="0.0075 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_3" pos="0.01125 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_4" pos="0.015 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_5" pos="0.01875 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_6" pos="0.0225 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_7" pos="0.02625 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_8" pos="0.03 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint name="core_end_pos_y" type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_9" pos="0.03375 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_10" pos="0.0375 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_11" pos="0.04125 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_12" pos="0.045 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_13" pos="0.04875 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_14" pos="0.0525 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_15" pos="0.05625 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_16" pos="0.06 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_17" pos="0.06375 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="strip_18" pos="0.0675 0 0">
          <inertial pos="0 0 0" mass="2.57175e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
      </body>
      <body name="rivet_pos" pos="0.075 0 0">
        <inertial pos="0 0 0" mass="0.000138576" diaginertia="1e-06 1e-06 1e-06"/>
        <joint name="rivet_pos_x" type="slide" axis="1 0 0"/>
        <joint name="rivet_pos_y" type="slide" axis="0 1 0"/>
        <joint name="rivet_pos_z" type="slide"/>
        <joint name="rivet_pos_rz"/>
        <joint name="rivet_pos_ry" axis="0 1 0"/>
        <joint name="rivet_pos_rx" axis="1 0 0"/>
        <body name="fin_root">
          <geom name="fin_root" size="0.00375 9.55e-05 0.0075" pos="0.00375 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
          <body name="fin" pos="0.0075 0 0">
            <joint name="fin_bend" stiffness="0.00151602"/>
            <geom name="fin_1" size="0.003125 9.55e-05 0.0109688" pos="0.001875 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_2" size="0.003125 9.55e-05 0.0132813" pos="0.008125 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_3" size="0.003125 9.55e-05 0.0155938" pos="0.014375 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_4" size="0.003125 9.55e-05 0.0179062" pos="0.020625 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_5" size="0.003125 9.55e-05 0.0202188" pos="0.026875 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_6" size="0.003125 9.55e-05 0.0225313" pos="0.033125 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_7" size="0.003125 9.55e-05 0.0248438" pos="0.039375 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
          </body>
        </body>
      </body>
    </body>
    <body name="strip_twist_1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_1" axis="1 0 0"/>
    </body>
    <body name="strip_twist_2">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_2" axis="1 0 0"/>
    </body>
    <body name="strip_twist_3">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_3" axis="1 0 0"/>
    </body>
    <body name="strip_twist_4">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_4" axis="1 0 0"/>
    </body>
    <body name="strip_twist_5">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_5" axis="1 0 0"/>
    </body>
    <body name="strip_twist_6">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_6" axis="1 0 0"/>
    </body>
    <body name="strip_twist_7">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_7" axis="1 0 0"/>
    </body>
    <body name="strip_twist_8">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_8" axis="1 0 0"/>
    </body>
    <body name="strip_twist_9">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_9" axis="1 0 0"/>
    </body>
    <body name="strip_twist_10">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_10" axis="1 0 0"/>
    </body>
    <body name="strip_twist_11">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_11" axis="1 0 0"/>
    </body>
    <body name="strip_twist_12">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_12" axis="1 0 0"/>
    </body>
    <body name="strip_twist_13">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_13" axis="1 0 0"/>
    </body>
    <body name="strip_twist_14">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_14" axis="1 0 0"/>
    </body>
    <body name="strip_twist_15">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_15" axis="1 0 0"/>
    </body>
    <body name="strip_twist_16">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_16" axis="1 0 0"/>
    </body>
    <body name="strip_twist_17">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_17" axis="1 0 0"/>
    </body>
    <body name="strip_twist_18">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="strip_twist_18" axis="1 0 0"/>
    </body>
  </worldbody>

  <deformable>
    <flex name="strip" dim="1" radius="0.0001905" rgba="0.9 0.45 0.55 1" body="core core strip_2 strip_3 strip_4 strip_5 strip_6 strip_7 strip_8 strip_9 strip_10 strip_11 strip_12 strip_13 strip_14 strip_15 strip_16 strip_17 strip_18 rivet_pos rivet_pos" vertex="0 0 0 0.00375 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 -0.00375 0 0 0 0 0" element="0 1 1 2 2 3 3 4 4 5 5 6 6 7 7 8 8 9 9 10 10 11 11 12 12 13 13 14 14 15 15 16 16 17 17 18 18 19 19 20">
      <contact contype="0" conaffinity="0"/>
      <elasticity young="1730000000" poisson="0.35" damping="6.15419e-06" section="box" sectionsize="0.0001905 0.0075"/>
    </flex>
  </deformable>

  <tendon>
    <fixed name="core_push" springlength="0">
      <joint joint="core_end_pos_y" coef="1"/>
    </fixed>
  </tendon>

  <equality>
    <flex flex="strip" solref="0.002" solimp="0.9999 0.9999"/>
  </equality>

  <actuator>
    <general name="bending_actuators" tendon="core_push" biastype="affine" gainprm="555.556" biasprm="0 -555.556"/>
  </actuator>

  <keyframe>
    <key name="assembled"/>
  </keyframe>
</mujoco>
