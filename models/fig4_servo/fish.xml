<mujoco model="fig4_servo">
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
      <inertial pos="-0.0475 0 0" mass="0.121124" diaginertia="9.94735e-05 0.000141867 6.69213e-05"/>
      <joint name="head_x" type="slide" axis="1 0 0"/>
      <joint name="head_y" type="slide" axis="0 1 0"/>
      <joint name="head_yaw"/>
      <geom name="head" size="0.0475 0.0225 0.06" pos="-0.0475 0 0" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.8 1" mass="0"/>
      <body name="core">
        <body name="arm_pos_2" pos="0 0 0.00828571">
          <inertial pos="0 0 0" mass="7.57646e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_3" pos="0 0 0.0124286">
          <inertial pos="0 0 0" mass="7.57646e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_4" pos="0 0 0.0165714">
          <inertial pos="0 0 0" mass="7.57646e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_5" pos="0 0 0.0207143">
          <inertial pos="0 0 0" mass="7.57646e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_6" pos="0 0 0.0248571">
          <inertial pos="0 0 0" mass="7.57646e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_7" pos="0 0 0.029">
          <inertial pos="0 0 0" mass="7.86786e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint name="core_end_pos_y" type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_8" pos="0.0040915 0 0.027221">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_9" pos="0.008183 0 0.0254419">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_10" pos="0.0122745 0 0.0236629">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_11" pos="0.016366 0 0.0218839">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_12" pos="0.0204575 0 0.0201048">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_13" pos="0.024549 0 0.0183258">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_14" pos="0.0286405 0 0.0165468">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_15" pos="0.032732 0 0.0147677">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_16" pos="0.0368235 0 0.0129887">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_17" pos="0.040915 0 0.0112097">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_18" pos="0.0450065 0 0.00943062">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_2" pos="0 0 -0.00828571">
          <inertial pos="0 0 0" mass="7.57646e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_3" pos="0 0 -0.0124286">
          <inertial pos="0 0 0" mass="7.57646e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_4" pos="0 0 -0.0165714">
          <inertial pos="0 0 0" mass="7.57646e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_5" pos="0 0 -0.0207143">
          <inertial pos="0 0 0" mass="7.57646e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_6" pos="0 0 -0.0248571">
          <inertial pos="0 0 0" mass="7.57646e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_7" pos="0 0 -0.029">
          <inertial pos="0 0 0" mass="7.86786e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint name="core_end_neg_y" type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_8" pos="0.0040915 0 -0.027221">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_9" pos="0.008183 0 -0.0254419">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_10" pos="0.0122745 0 -0.0236629">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_11" pos="0.016366 0 -0.0218839">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_12" pos="0.0204575 0 -0.0201048">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_13" pos="0.024549 0 -0.0183258">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_14" pos="0.0286405 0 -0.0165468">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_15" pos="0.032732 0 -0.0147677">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_16" pos="0.0368235 0 -0.0129887">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_17" pos="0.040915 0 -0.0112097">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_18" pos="0.0450065 0 -0.00943062">
          <inertial pos="0 0 0" mass="8.15926e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
      </body>
      <body name="rivet_pos" pos="0.0531895 0 0.00587255">
        <inertial pos="0 0 0" mass="0.000172389" diaginertia="1e-06 1e-06 1e-06"/>
        <joint name="rivet_pos_x" type="slide" axis="1 0 0"/>
        <joint name="rivet_pos_y" type="slide" axis="0 1 0"/>
        <joint name="rivet_pos_z" type="slide"/>
        <joint name="rivet_pos_rz"/>
        <joint name="rivet_pos_ry" armature="1e-06" axis="0 1 0"/>
        <joint name="rivet_pos_rx" axis="1 0 0"/>
        <body name="rivet_neg" pos="0 0 -0.0117451">
          <inertial pos="0 0 0" mass="0.000172389" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="rivet_x" type="slide" axis="1 0 0"/>
          <joint name="rivet_y" type="slide" axis="0 1 0"/>
          <joint name="rivet_z" type="slide"/>
          <joint name="rivet_hinge" armature="1e-06" axis="0 1 0"/>
        </body>
        <body name="fin_root" quat="0.998007 -2.30422e-05 -0.0630968 -1.45679e-06">
          <geom name="fin_root" size="0.004875 6.35e-05 0.01" pos="0.004875 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
          <body name="fin" pos="0.00975 0 0">
            <joint name="fin_bend" stiffness="0.00071635"/>
            <geom name="fin_1" size="0.0040625 6.35e-05 0.019375" pos="0.0024375 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_2" size="0.0040625 6.35e-05 0.025625" pos="0.0105625 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_3" size="0.0040625 6.35e-05 0.031875" pos="0.0186875 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_4" size="0.0040625 6.35e-05 0.038125" pos="0.0268125 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_5" size="0.0040625 6.35e-05 0.044375" pos="0.0349375 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_6" size="0.0040625 6.35e-05 0.050625" pos="0.0430625 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
            <geom name="fin_7" size="0.0040625 6.35e-05 0.056875" pos="0.0511875 0 0" type="box" contype="0" conaffinity="0" rgba="0.35 0.5 0.75 1" density="1200"/>
          </body>
        </body>
      </body>
    </body>
    <body name="arm_pos_twist_1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_1" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_2">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_2" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_3">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_3" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_4">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_4" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_5">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_5" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_6">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_6" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_7">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_7" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_8">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_8" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_9">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_9" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_10">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_10" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_11">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_11" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_12">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_12" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_13">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_13" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_14">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_14" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_15">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_15" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_16">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_16" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_17">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_17" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_18">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_pos_twist_18" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_1" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_2">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_2" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_3">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_3" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_4">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_4" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_5">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_5" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_6">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_6" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_7">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_7" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_8">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_8" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_9">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_9" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_10">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_10" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_11">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_11" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_12">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_12" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_13">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_13" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_14">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_14" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_15">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_15" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_16">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_16" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_17">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_17" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_18">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="2.65561e-09 2.65561e-09 2.65561e-09"/>
      <joint name="arm_neg_twist_18" axis="1 0 0"/>
    </body>
  </worldbody>

  <deformable>
    <flex name="arm_pos" dim="1" radius="0.000381" rgba="0.9 0.45 0.55 1" body="core core arm_pos_2 arm_pos_3 arm_pos_4 arm_pos_5 arm_pos_6 arm_pos_7 arm_pos_8 arm_pos_9 arm_pos_10 arm_pos_11 arm_pos_12 arm_pos_13 arm_pos_14 arm_pos_15 arm_pos_16 arm_pos_17 arm_pos_18 rivet_pos rivet_pos" vertex="0 0 0 0 0 0.00414286 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 -0.0040915 0 0.00177903 0 0 0" element="0 1 1 2 2 3 3 4 4 5 5 6 6 7 7 8 8 9 9 10 10 11 11 12 12 13 13 14 14 15 15 16 16 17 17 18 18 19 19 20">
      <contact contype="0" conaffinity="0"/>
      <elasticity young="1730000000" poisson="0.35" damping="6.2108e-06" section="box" sectionsize="0.000381 0.01"/>
    </flex>
    <flex name="arm_neg" dim="1" radius="0.000381" rgba="0.9 0.45 0.55 1" body="core core arm_neg_2 arm_neg_3 arm_neg_4 arm_neg_5 arm_neg_6 arm_neg_7 arm_neg_8 arm_neg_9 arm_neg_10 arm_neg_11 arm_neg_12 arm_neg_13 arm_neg_14 arm_neg_15 arm_neg_16 arm_neg_17 arm_neg_18 rivet_neg rivet_neg" vertex="0 0 0 0 0 -0.00414286 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 -0.0040915 0 -0.00177903 0 0 0" element="0 1 1 2 2 3 3 4 4 5 5 6 6 7 7 8 8 9 9 10 10 11 11 12 12 13 13 14 14 15 15 16 16 17 17 18 18 19 19 20">
      <contact contype="0" conaffinity="0"/>
      <elasticity young="1730000000" poisson="0.35" damping="6.2108e-06" section="box" sectionsize="0.000381 0.01"/>
    </flex>
  </deformable>

  <tendon>
    <fixed name="core_push" springlength="0">
      <joint joint="core_end_pos_y" coef="0.5"/>
      <joint joint="core_end_neg_y" coef="0.5"/>
    </fixed>
  </tendon>

  <equality>
    <joint name="rivet_x" joint1="rivet_x" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="rivet_y" joint1="rivet_y" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="rivet_z" joint1="rivet_z" polycoef="0.0117451 1 0 0 0" solref="0.002" solimp="0.9999 0.9999"/>
    <flex flex="arm_pos" solref="0.002" solimp="0.9999 0.9999"/>
    <flex flex="arm_neg" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="core_end_pos" joint1="core_end_pos_y" active="false" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="core_end_neg" joint1="core_end_neg_y" active="false" solref="0.002" solimp="0.9999 0.9999"/>
  </equality>

  <actuator>
    <general name="servo" tendon="core_push" forcelimited="true" forcerange="-10.8 10.8" biastype="affine" gainprm="6187.94" biasprm="0 -6187.94 -11.1247"/>
  </actuator>

  <keyframe>
    <key name="assembled" qpos="0 0 0 8.85097e-07 0.000304192 -2.8796e-05 4.57344e-07 0.000891386 -0.000105844 -4.86322e-06 0.00172097 -0.000224977 -1.83916e-05 0.00273393 -0.000385965 -4.13858e-05 0.00386841 -0.000579605 -7.1918e-05 0.00506901 -0.000792069 -0.000103972 0.00521291 -0.000891974 -0.00019125 0.00561083 -0.00107281 -0.000347852 0.00625438 -0.00132861 -0.000583057 0.00712653 -0.00164975 -0.000900477 0.00820442 -0.00202486 -0.00129856 0.00946233 -0.00244241 -0.00177187 0.0108743 -0.0028918 -0.0023128 0.0124161 -0.00336411 -0.00291308 0.0140667 -0.00385221 -0.00356501 0.0158092 -0.00435073 -0.00426221 0.0176303 -0.00485566 8.86187e-07 0.000304214 2.87973e-05 4.60812e-07 0.000891717 0.000105889 -4.86061e-06 0.001722 0.000225164 -1.83927e-05 0.00273585 0.000386373 -4.13805e-05 0.00387112 0.000580239 -7.18872e-05 0.00507239 0.000792899 -0.000103926 0.00521595 0.000892859 -0.000191227 0.0056137 0.00107384 -0.000347878 0.00625712 0.00132983 -0.000583163 0.0071292 0.00165121 -0.000900696 0.00820707 0.00202659 -0.00129891 0.00946496 0.00244442 -0.00177233 0.0108768 0.0028941 -0.00231333 0.0124184 0.00336668 -0.00291359 0.0140688 0.00385506 -0.00356543 0.0158108 0.00435383 -0.00426246 0.0176314 0.00485902 -0.00579327 0.0214703 -0.00586287 0.532988 0.126243 4.65468e-05 1.9518e-06 1.13023e-09 0.0117297 -0.252555 0 0.00365875 0.0147531 0.0344255 0.0641691 0.103649 0.150061 -0.328231 -0.343968 -0.353197 -0.356678 -0.355021 -0.348766 -0.33849 -0.324857 -0.308587 -0.290372 -0.270817 -0.249254 -0.00364768 -0.0146975 -0.0342791 -0.0639369 -0.103378 -0.149782 0.328479 0.344266 0.353568 0.35714 0.355582 0.349424 0.339233 0.325669 0.309452 0.291285 0.271776 0.25028" ctrl="0.0050707"/>
  </keyframe>
</mujoco>
