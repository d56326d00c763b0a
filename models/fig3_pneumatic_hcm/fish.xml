<mujoco model="fig3_pneumatic_hcm">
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
      <inertial pos="-0.03 0 0" mass="0.0409159" diaginertia="8.80511e-06 1.28967e-05 1.06381e-05"/>
      <joint name="head_x" type="slide" axis="1 0 0"/>
      <joint name="head_y" type="slide" axis="0 1 0"/>
      <joint name="head_yaw"/>
      <geom name="head" size="0.03 0.02 0.026" pos="-0.03 0 0" type="ellipsoid" contype="0" conaffinity="0" rgba="0.85 0.85 0.8 1" mass="0"/>
      <body name="core">
        <body name="arm_pos_2" pos="0 0 0.00833333">
          <inertial pos="0 0 0" mass="2.8575e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_3" pos="0 0 0.0125">
          <inertial pos="0 0 0" mass="2.94154e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint name="core_end_pos_y" type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_4" pos="0.00440572 0 0.0122691">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_5" pos="0.00881144 0 0.0120382">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_6" pos="0.0132172 0 0.0118073">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_7" pos="0.0176229 0 0.0115764">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_8" pos="0.0220286 0 0.0113455">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_9" pos="0.0264343 0 0.0111146">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_10" pos="0.03084 0 0.0108837">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_11" pos="0.0352457 0 0.0106528">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_12" pos="0.0396515 0 0.010422">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_13" pos="0.0440572 0 0.0101911">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_14" pos="0.0484629 0 0.00996017">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_15" pos="0.0528686 0 0.00972927">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_16" pos="0.0572743 0 0.00949838">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_17" pos="0.0616801 0 0.00926749">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_pos_18" pos="0.0660858 0 0.00903659">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_2" pos="0 0 -0.00833333">
          <inertial pos="0 0 0" mass="2.8575e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_3" pos="0 0 -0.0125">
          <inertial pos="0 0 0" mass="2.94154e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint name="core_end_neg_y" type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_4" pos="0.00440572 0 -0.0122691">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_5" pos="0.00881144 0 -0.0120382">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_6" pos="0.0132172 0 -0.0118073">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_7" pos="0.0176229 0 -0.0115764">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_8" pos="0.0220286 0 -0.0113455">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_9" pos="0.0264343 0 -0.0111146">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_10" pos="0.03084 0 -0.0108837">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_11" pos="0.0352457 0 -0.0106528">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_12" pos="0.0396515 0 -0.010422">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_13" pos="0.0440572 0 -0.0101911">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_14" pos="0.0484629 0 -0.00996017">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_15" pos="0.0528686 0 -0.00972927">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_16" pos="0.0572743 0 -0.00949838">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_17" pos="0.0616801 0 -0.00926749">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
        <body name="arm_neg_18" pos="0.0660858 0 -0.00903659">
          <inertial pos="0 0 0" mass="3.02559e-05" diaginertia="1e-12 1e-12 1e-12"/>
          <joint type="slide" axis="1 0 0"/>
          <joint type="slide" axis="0 1 0"/>
          <joint type="slide"/>
        </body>
      </body>
      <body name="rivet_pos" pos="0.0748972 0 0.0085748">
        <inertial pos="0 0 0" mass="9.53838e-05" diaginertia="1e-06 1e-06 1e-06"/>
        <joint name="rivet_pos_x" type="slide" axis="1 0 0"/>
        <joint name="rivet_pos_y" type="slide" axis="0 1 0"/>
        <joint name="rivet_pos_z" type="slide"/>
        <joint name="rivet_pos_rz"/>
        <joint name="rivet_pos_ry" armature="1e-06" axis="0 1 0"/>
        <joint name="rivet_pos_rx" axis="1 0 0"/>
        <body name="rivet_neg" pos="0 0 -0.0171496">
          <inertial pos="0 0 0" mass="9.53838e-05" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="rivet_x" type="slide" axis="1 0 0"/>
          <joint name="rivet_y" type="slide" axis="0 1 0"/>
          <joint name="rivet_z" type="slide"/>
          <joint name="rivet_hinge" armature="1e-06" axis="0 1 0"/>
        </body>
        <body name="fin_root" quat="0.996541 8.30955e-05 -0.0830972 6.92896e-06">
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
    <body name="arm_pos_twist_1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_1" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_2">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_2" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_3">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_3" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_4">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_4" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_5">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_5" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_6">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_6" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_7">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_7" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_8">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_8" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_9">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_9" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_10">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_10" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_11">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_11" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_12">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_12" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_13">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_13" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_14">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_14" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_15">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_15" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_16">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_16" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_17">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_17" axis="1 0 0"/>
    </body>
    <body name="arm_pos_twist_18">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_pos_twist_18" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_1">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_1" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_2">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_2" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_3">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_3" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_4">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_4" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_5">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_5" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_6">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_6" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_7">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_7" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_8">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_8" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_9">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_9" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_10">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_10" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_11">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_11" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_12">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_12" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_13">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_13" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_14">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_14" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_15">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_15" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_16">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_16" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_17">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_17" axis="1 0 0"/>
    </body>
    <body name="arm_neg_twist_18">
      <inertial pos="0 0 0" mass="1e-09" diaginertia="1e-09 1e-09 1e-09"/>
      <joint name="arm_neg_twist_18" axis="1 0 0"/>
    </body>
  </worldbody>

  <deformable>
    <flex name="arm_pos" dim="1" radius="0.0001905" rgba="0.9 0.45 0.55 1" body="core core arm_pos_2 arm_pos_3 arm_pos_4 arm_pos_5 arm_pos_6 arm_pos_7 arm_pos_8 arm_pos_9 arm_pos_10 arm_pos_11 arm_pos_12 arm_pos_13 arm_pos_14 arm_pos_15 arm_pos_16 arm_pos_17 arm_pos_18 rivet_pos rivet_pos" vertex="0 0 0 0 0 0.00416667 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 -0.00440572 0 0.000230894 0 0 0" element="0 1 1 2 2 3 3 4 4 5 5 6 6 7 7 8 8 9 9 10 10 11 11 12 12 13 13 14 14 15 15 16 16 17 17 18 18 19 19 20">
      <contact contype="0" conaffinity="0"/>
      <elasticity young="1730000000" poisson="0.35" damping="8.37653e-06" section="box" sectionsize="0.0001905 0.0075"/>
    </flex>
    <flex name="arm_neg" dim="1" radius="0.0001905" rgba="0.9 0.45 0.55 1" body="core core arm_neg_2 arm_neg_3 arm_neg_4 arm_neg_5 arm_neg_6 arm_neg_7 arm_neg_8 arm_neg_9 arm_neg_10 arm_neg_11 arm_neg_12 arm_neg_13 arm_neg_14 arm_neg_15 arm_neg_16 arm_neg_17 arm_neg_18 rivet_neg rivet_neg" vertex="0 0 0 0 0 -0.00416667 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 -0.00440572 0 -0.000230894 0 0 0" element="0 1 1 2 2 3 3 4 4 5 5 6 6 7 7 8 8 9 9 10 10 11 11 12 12 13 13 14 14 15 15 16 16 17 17 18 18 19 19 20">
      <contact contype="0" conaffinity="0"/>
      <elasticity young="1730000000" poisson="0.35" damping="8.37653e-06" section="box" sectionsize="0.0001905 0.0075"/>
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
    <joint name="rivet_z" joint1="rivet_z" polycoef="0.0171496 1 0 0 0" solref="0.002" solimp="0.9999 0.9999"/>
    <flex flex="arm_pos" solref="0.002" solimp="0.9999 0.9999"/>
    <flex flex="arm_neg" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="core_end_pos" joint1="core_end_pos_y" active="false" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="core_end_neg" joint1="core_end_neg_y" active="false" solref="0.002" solimp="0.9999 0.9999"/>
  </equality>

  <actuator>
    <general name="bending_actuators" tendon="core_push" biastype="affine" gainprm="555.556" biasprm="0 -555.556"/>
  </actuator>

  <keyframe>
    <key name="assembled" qpos="0 0 0 2.48914e-07 0.000393007 -2.25048e-05 -1.54671e-06 0.00115129 -9.98298e-05 -5.77331e-06 0.00130797 -0.000133835 -2.17954e-05 0.00163202 -0.000209487 -6.5899e-05 0.00218688 -0.000349832 -0.000161344 0.00301551 -0.000572257 -0.000332865 0.0041329 -0.00088444 -0.000607551 0.00554791 -0.00129043 -0.00099372 0.00722179 -0.00177778 -0.0014935 0.00911908 -0.00233396 -0.00210095 0.0112024 -0.00294522 -0.00280349 0.0134347 -0.0035978 -0.00358531 0.0157824 -0.00427956 -0.0044307 0.0182181 -0.00498082 -0.00532594 0.0207206 -0.00569451 -0.00625998 0.0232738 -0.00641572 -0.00722445 0.0258663 -0.00714115 2.43687e-07 0.000392313 2.24396e-05 -1.56062e-06 0.00114524 9.87801e-05 -5.84725e-06 0.00130263 0.000132618 -2.18129e-05 0.00162599 0.000207532 -6.59943e-05 0.00218156 0.000347189 -0.000162302 0.00301449 0.000569504 -0.000335241 0.00413725 0.000881307 -0.000605207 0.00554099 0.00128119 -0.000985424 0.0072032 0.00176193 -0.00148032 0.00909265 0.00231241 -0.00208538 0.0111733 0.00291933 -0.00278849 0.0134076 0.00356883 -0.00357306 0.0157604 0.00424824 -0.00442215 0.0182022 0.0049474 -0.00532104 0.0207105 0.00565894 -0.00625792 0.0232684 0.00637782 -0.00722394 0.0258638 0.00710073 -0.009225 0.0311398 -0.00859644 0.662212 0.166691 -0.000169112 3.99302e-07 -2.55441e-09 0.0171473 -0.332773 0 0.00295922 0.0124749 -0.215793 -0.25595 -0.282012 -0.298416 -0.308673 -0.314954 -0.316317 -0.312786 -0.303996 -0.289671 -0.270063 -0.246059 -0.218821 -0.189417 -0.158652 -0.125662 -0.00297798 -0.0126288 0.214604 0.25502 0.280872 0.296698 0.306174 0.310801 0.311034 0.306745 0.297516 0.282939 0.263056 0.238671 0.211032 0.181308 0.150364 0.116523" ctrl="0.00114827"/>
  </keyframe>
</mujoco>
