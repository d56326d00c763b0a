<mujoco model="hcm_clip">
  <compiler angle="radian"/>

  <option timestep="0.001" gravity="0 0 0" integrator="discrete" iterations="1000">
    <flag contact="disable"/>
  </option>

  <size nkey="2"/>

  <worldbody>
    <light name="top" pos="0.05 -0.3 0.3" dir="0 0.707107 -0.707107"/>
    <body name="core">
      <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
      <joint name="core_rotation"/>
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

  <equality>
    <joint name="core_drive" joint1="core_rotation" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="rivet_x" joint1="rivet_x" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="rivet_y" joint1="rivet_y" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="rivet_z" joint1="rivet_z" polycoef="0.0171496 1 0 0 0" solref="0.002" solimp="0.9999 0.9999"/>
    <flex flex="arm_pos" solref="0.002" solimp="0.9999 0.9999"/>
    <flex flex="arm_neg" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="core_end_pos" joint1="core_end_pos_y" active="false" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="core_end_neg" joint1="core_end_neg_y" active="false" solref="0.002" solimp="0.9999 0.9999"/>
  </equality>

  <keyframe>
    <key name="assembled" qpos="2.39885e-11 2.4908e-07 0.000393027 -2.25067e-05 -1.54601e-06 0.00115137 -9.98428e-05 -5.77141e-06 0.00130804 -0.000133849 -2.17888e-05 0.00163203 -0.000209497 -6.58773e-05 0.00218679 -0.00034983 -0.000161295 0.00301529 -0.000572244 -0.000332783 0.00413256 -0.000884431 -0.000607439 0.00554747 -0.00129045 -0.000993583 0.00722127 -0.00177784 -0.00149335 0.00911851 -0.00233408 -0.00210079 0.0112018 -0.00294541 -0.00280334 0.013434 -0.00359808 -0.00358517 0.0157817 -0.00427992 -0.00443058 0.0182175 -0.00498129 -0.00532586 0.0207199 -0.00569509 -0.00625994 0.0232732 -0.0064164 -0.00722448 0.0258658 -0.00714194 2.43686e-07 0.000392118 2.24213e-05 -1.56076e-06 0.00114484 9.87232e-05 -5.84737e-06 0.00130222 0.000132549 -2.18055e-05 0.0016255 0.000207425 -6.59619e-05 0.00218091 0.000347012 -0.000162227 0.00301367 0.000569241 -0.000335114 0.00413627 0.000880956 -0.000605026 0.00553989 0.00128075 -0.000985198 0.00720202 0.00176142 -0.00148007 0.00909145 0.00231183 -0.00208513 0.0111721 0.00291869 -0.00278826 0.0134064 0.00356814 -0.00357288 0.0157593 0.0042475 -0.00442202 0.0182013 0.00494662 -0.00532096 0.0207096 0.00565811 -0.0062579 0.0232676 0.00637694 -0.00722397 0.0258631 0.0070998 0.00295819 0.0124718 -0.215807 -0.255972 -0.282043 -0.298455 -0.30872 -0.315015 -0.316388 -0.312866 -0.304084 -0.289765 -0.270162 -0.246161 -0.218925 -0.189521 -0.158757 -0.125767 -0.00298025 -0.0126301 0.214549 0.254975 0.280839 0.29667 0.306149 0.310779 0.311014 0.306728 0.297502 0.282926 0.263044 0.238658 0.211016 0.181288 0.150341 0.116496 -0.00922516 0.0311393 -0.00859747 0.66223 0.166718 -0.000197823 3.99603e-07 -2.58559e-09 0.0171473 -0.332788"/>
    <key name="assembled_mirror" qpos="-2.42743e-11 2.44686e-07 -0.00039232 -2.24391e-05 -1.56481e-06 -0.00114896 -9.94596e-05 -5.81983e-06 -0.00130598 -0.000133425 -2.19463e-05 -0.00163112 -0.000209135 -6.63731e-05 -0.00218823 -0.000349687 -0.000162367 -0.00301956 -0.000572208 -0.000334554 -0.00413951 -0.000884164 -0.000609804 -0.00555644 -0.00128942 -0.000996379 -0.00723173 -0.00177561 -0.00149633 -0.00912996 -0.00233025 -0.00210376 -0.011214 -0.00293967 -0.00280607 -0.0134466 -0.00359019 -0.00358749 -0.0157945 -0.00426969 -0.00443234 -0.0182303 -0.00496859 -0.00532691 -0.0207327 -0.00567982 -0.00626014 -0.0232858 -0.00639849 -0.00722366 -0.025878 -0.00712134 2.44504e-07 -0.000396624 2.28484e-05 -1.55421e-06 -0.00115438 0.000100076 -5.83801e-06 -0.00131178 0.000134179 -2.19571e-05 -0.00163669 0.000209934 -6.66757e-05 -0.00219559 0.000351151 -0.000163884 -0.00303225 0.000575368 -0.000337996 -0.00415852 0.00088922 -0.000609207 -0.00556508 0.00129113 -0.000990523 -0.00722919 0.00177378 -0.00148615 -0.00911947 0.00232598 -0.00209144 -0.0111999 0.00293443 -0.00279421 -0.0134332 0.00358529 -0.00357796 -0.0157843 0.00426595 -0.00442592 -0.0182241 0.00496631 -0.00532348 -0.0207301 0.00567905 -0.00625894 -0.0232856 0.00639914 -0.00722351 -0.0258787 0.00712328 -0.00298754 -0.0125541 0.215384 0.255385 0.281241 0.297486 0.307575 0.313591 0.314735 0.311004 0.302062 0.287612 0.267923 0.243868 0.216604 0.187189 0.156424 0.123442 0.00292266 0.0125849 -0.215856 -0.256065 -0.281684 -0.297407 -0.306817 -0.311391 -0.311571 -0.307225 -0.297941 -0.283315 -0.263415 -0.239053 -0.211462 -0.181798 -0.150919 -0.117157 -0.00922172 -0.0311501 -0.00857137 -0.661831 0.166077 -0.000455532 3.92332e-07 1.56073e-09 0.0171473 -0.332453"/>
  </keyframe>
</mujoco>
