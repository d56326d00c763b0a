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
    <key name="assembled" qpos="2.74714e-11 2.4735e-07 0.000390157 -2.22369e-05 -1.54124e-06 0.00113929 -9.78832e-05 -5.82968e-06 0.00129653 -0.000131506 -2.16538e-05 0.00161835 -0.000205714 -6.54143e-05 0.00217123 -0.000344178 -0.00016075 0.00299997 -0.000564706 -0.000331822 0.00411674 -0.000874075 -0.00059916 0.00551385 -0.00127127 -0.000977804 0.00717288 -0.0017504 -0.00147111 0.00905957 -0.00229941 -0.00207483 0.0111382 -0.00290511 -0.00277814 0.013373 -0.00355413 -0.00356402 0.0157278 -0.00423349 -0.00441573 0.0181733 -0.00493302 -0.00531945 0.0206879 -0.00564546 -0.00626228 0.0232534 -0.00636544 -0.00723527 0.0258576 -0.00708958 2.46096e-07 0.000393888 2.25879e-05 -1.5548e-06 0.00115104 9.97018e-05 -5.77477e-06 0.00130808 0.000133708 -2.17573e-05 0.00163201 0.000209195 -6.55347e-05 0.00218492 0.000348832 -0.00016068 0.00301237 0.000570759 -0.000332209 0.00412993 0.000882828 -0.000600822 0.00552938 0.00128384 -0.00098112 0.00719079 0.00176735 -0.00147663 0.00908021 0.00232133 -0.00208258 0.011161 0.00293222 -0.00278665 0.0133954 0.00358598 -0.00357239 0.0157483 0.00426994 -0.00442315 0.0181909 0.00497394 -0.00532464 0.020701 0.00569066 -0.00626523 0.023262 0.00641499 -0.00723636 0.0258622 0.0071436 0.00297966 0.0126573 -0.217818 -0.258398 -0.284379 -0.300371 -0.310035 -0.314853 -0.315434 -0.311315 -0.302266 -0.288045 -0.26837 -0.244155 -0.216558 -0.186743 -0.155528 -0.123037 -0.00295769 -0.0125373 0.219904 0.260244 0.286616 0.303058 0.313254 0.318892 0.320506 0.317548 0.309556 0.296024 0.276999 0.2533 0.226195 0.196837 0.166107 0.134087 -0.00925096 0.0311515 -0.00854202 0.665373 0.166362 0.000632887 3.79063e-07 2.68129e-09 0.0171473 -0.333798"/>
    <key name="assembled_mirror" qpos="-2.75123e-11 2.45068e-07 -0.000386336 -2.18808e-05 -1.55151e-06 -0.00112992 -9.65213e-05 -5.85413e-06 -0.00128739 -0.000129882 -2.1543e-05 -0.00160787 -0.000203223 -6.47387e-05 -0.00215724 -0.000339959 -0.000158597 -0.00297964 -0.000557695 -0.000327505 -0.00408959 -0.00086395 -0.000595717 -0.00548937 -0.0012608 -0.000973816 -0.0071477 -0.00173832 -0.0014664 -0.0090336 -0.00228552 -0.00206964 -0.011112 -0.00288944 -0.00277165 -0.0133455 -0.00353627 -0.0035565 -0.0156994 -0.00421348 -0.00441108 -0.0181494 -0.00491198 -0.005317 -0.0206676 -0.00562319 -0.00626216 -0.0232366 -0.00634192 -0.00723699 -0.0258437 -0.00706471 2.50865e-07 -0.000395171 2.27111e-05 -1.53254e-06 -0.00115404 0.000100146 -5.72242e-06 -0.00131077 0.000134202 -2.15649e-05 -0.00163322 0.000209553 -6.48547e-05 -0.00218275 0.000348728 -0.000159654 -0.00300836 0.000570931 -0.00033126 -0.00412578 0.00088408 -0.000599538 -0.00552388 0.00128606 -0.00097826 -0.00718134 0.00176999 -0.0014718 -0.0090665 0.00232454 -0.00207814 -0.0111472 0.00293749 -0.0027832 -0.0133823 0.00359374 -0.00357004 -0.0157359 0.00428033 -0.00442199 -0.0181792 0.0049871 -0.00532461 -0.0206899 0.00570663 -0.00626635 -0.0232514 0.00643384 -0.00723858 -0.025852 0.00716534 -0.00303947 -0.0127671 0.216308 0.257053 0.283263 0.299473 0.309209 0.314136 0.3144 0.310118 0.300958 0.286461 0.266729 0.242741 0.215026 0.185088 0.153977 0.121416 0.00292125 0.0124703 -0.22032 -0.260852 -0.287512 -0.303993 -0.314259 -0.31994 -0.321459 -0.3185 -0.310943 -0.297472 -0.2784 -0.254652 -0.227485 -0.198106 -0.167411 -0.135344 -0.00925596 -0.0311428 -0.00851438 -0.666006 0.166037 -0.00131138 3.72216e-07 -4.02507e-09 0.0171473 -0.334162"/>
  </keyframe>
</mujoco>
