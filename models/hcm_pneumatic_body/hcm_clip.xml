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
        <joint type="slide" axis="0 1 0"/>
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
        <joint type="slide" axis="0 1 0"/>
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
    <body name="pusher">
      <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
      <joint name="push" type="slide" axis="0 1 0"/>
    </body>
    <body name="rivet_pos" pos="0.0748972 0 0.0085748">
      <inertial pos="0 0 0" mass="9.53838e-05" diaginertia="1e-06 1e-06 1e-06"/>
      <joint name="rivet_pos" type="free"/>
      <body name="rivet_neg" pos="0 0 -0.0171496">
        <inertial pos="0 0 0" mass="9.53838e-05" diaginertia="1e-06 1e-06 1e-06"/>
        <joint name="rivet_x" type="slide" axis="1 0 0"/>
        <joint name="rivet_y" type="slide" axis="0 1 0"/>
        <joint name="rivet_z" type="slide"/>
        <joint name="rivet_hinge" axis="0 1 0"/>
      </body>
    </body>
  </worldbody>

  <deformable>
    <flex name="arm_pos" dim="1" radius="0.0001905" rgba="0.9 0.45 0.55 1" body="core core arm_pos_2 arm_pos_3 arm_pos_4 arm_pos_5 arm_pos_6 arm_pos_7 arm_pos_8 arm_pos_9 arm_pos_10 arm_pos_11 arm_pos_12 arm_pos_13 arm_pos_14 arm_pos_15 arm_pos_16 arm_pos_17 arm_pos_18 rivet_pos rivet_pos" vertex="0 0 0 0 0 0.00416667 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 -0.00440572 0 0.000230894 0 0 0" element="0 1 1 2 2 3 3 4 4 5 5 6 6 7 7 8 8 9 9 10 10 11 11 12 12 13 13 14 14 15 15 16 16 17 17 18 18 19 19 20">
      <contact contype="0" conaffinity="0"/>
      <elasticity young="1730000000" poisson="0.35" damping="0.000329785" section="box" sectionsize="0.0001905 0.0075"/>
    </flex>
    <flex name="arm_neg" dim="1" radius="0.0001905" rgba="0.9 0.45 0.55 1" body="core core arm_neg_2 arm_neg_3 arm_neg_4 arm_neg_5 arm_neg_6 arm_neg_7 arm_neg_8 arm_neg_9 arm_neg_10 arm_neg_11 arm_neg_12 arm_neg_13 arm_neg_14 arm_neg_15 arm_neg_16 arm_neg_17 arm_neg_18 rivet_neg rivet_neg" vertex="0 0 0 0 0 -0.00416667 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 -0.00440572 0 -0.000230894 0 0 0" element="0 1 1 2 2 3 3 4 4 5 5 6 6 7 7 8 8 9 9 10 10 11 11 12 12 13 13 14 14 15 15 16 16 17 17 18 18 19 19 20">
      <contact contype="0" conaffinity="0"/>
      <elasticity young="1730000000" poisson="0.35" damping="0.000329785" section="box" sectionsize="0.0001905 0.0075"/>
    </flex>
  </deformable>

  <equality>
    <joint name="core_drive" joint1="core_rotation" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="push_drive" joint1="push" solref="0.002" solimp="0.9999 0.9999"/>
    <connect name="core_end_pos" body1="arm_pos_3" body2="pusher" anchor="0 0 0" active="false" solref="0.002" solimp="0.9999 0.9999"/>
    <connect name="core_end_neg" body1="arm_neg_3" body2="pusher" anchor="0 0 0" active="false" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="rivet_x" joint1="rivet_x" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="rivet_y" joint1="rivet_y" solref="0.002" solimp="0.9999 0.9999"/>
    <joint name="rivet_z" joint1="rivet_z" polycoef="0.0171496 1 0 0 0" solref="0.002" solimp="0.9999 0.9999"/>
    <flex flex="arm_pos" solref="0.002" solimp="0.99 0.999"/>
    <flex flex="arm_neg" solref="0.002" solimp="0.99 0.999"/>
  </equality>

  <keyframe>
    <key name="assembled" qpos="6.55088e-11 1.68702e-07 0.00033014 -0.000180075 -1.6504e-06 0.000940064 -0.000518341 4.67783e-06 0.00110271 -0.000548154 1.35867e-06 0.001439 -0.000615769 -2.58131e-05 0.00200639 -0.000740116 -9.62855e-05 0.00283709 -0.000933697 -0.000230433 0.00394063 -0.00120174 -0.000445777 0.00530962 -0.00154334 -0.000755034 0.00692647 -0.00195339 -0.00116273 0.00876241 -0.00242258 -0.00166686 0.0107859 -0.00294024 -0.00225938 0.0129639 -0.00349517 -0.00292838 0.0152653 -0.00407698 -0.00366071 0.0176627 -0.00467697 -0.00444539 0.0201362 -0.00528884 -0.00527118 0.0226674 -0.00590762 -0.00613045 0.0252447 -0.00653014 3.43276e-07 0.000376205 0.000183762 -9.44647e-07 0.00108576 0.000537598 2.36467e-05 0.00123372 0.000571969 4.10672e-05 0.00152649 0.000642915 4.11608e-05 0.00201554 0.000770587 3.82993e-06 0.00276171 0.000978668 -9.46556e-05 0.00379053 0.00127902 -0.000279231 0.00511084 0.00167646 -0.000567979 0.00670673 0.00216591 -0.000973946 0.00855709 0.00273914 -0.00149913 0.0106282 0.00338274 -0.0021229 0.0128614 0.00407528 -0.00282746 0.0152169 0.00480176 -0.00359423 0.0176615 0.0055502 -0.00440695 0.0201696 0.00631201 -0.00525265 0.0227221 0.00708149 -0.00612214 0.0253063 0.00785513 0.00387403 0.0150285 -0.19206 -0.228186 -0.251596 -0.266327 -0.274812 -0.278222 -0.277024 -0.271223 -0.260711 -0.245367 -0.225364 -0.201326 -0.17419 -0.144889 -0.114193 -0.081888 -0.00240409 -0.0111088 0.219908 0.263655 0.294996 0.314908 0.328041 0.33664 0.341527 0.343165 0.340309 0.329214 0.311666 0.288522 0.261537 0.232233 0.201616 0.169987 0 0.0669035 0.0304732 0.000810371 0.945641 -0.0134917 0.0693956 0.317434 2.68523e-07 -2.37255e-08 0.0171473 -0.314073"/>
    <key name="assembled_mirror" qpos="-1.87657e-11 2.6449e-07 -0.000359687 -0.000181969 -1.27403e-06 -0.0010321 -0.00052916 1.49635e-05 -0.00118566 -0.00056176 2.2972e-05 -0.00149744 -0.00063215 1.00779e-05 -0.00202749 -0.000761625 -4.57756e-05 -0.00283063 -0.000970373 -0.00016714 -0.00391867 -0.00126495 -0.000374372 -0.00528635 -0.00164512 -0.000681478 -0.0069134 -0.00210458 -0.00109463 -0.00877073 -0.0026331 -0.00161129 -0.0108232 -0.00321795 -0.00221939 -0.0130306 -0.00384477 -0.00290456 -0.0153584 -0.00450136 -0.0036505 -0.0177759 -0.00517748 -0.00444352 -0.0202603 -0.00586587 -0.00527254 -0.0227946 -0.00656153 -0.00612925 -0.0253664 -0.00726123 2.47228e-07 -0.000355052 0.000181586 -1.34623e-06 -0.00101823 0.000527299 1.33434e-05 -0.00117319 0.00055949 1.95479e-05 -0.00148945 0.000629681 4.04064e-06 -0.00202863 0.000759282 -5.42678e-05 -0.00283711 0.00096582 -0.000178054 -0.00392931 0.00125648 -0.000387427 -0.00529992 0.00163101 -0.000696124 -0.00692862 0.00208312 -0.00110933 -0.00878478 0.00260229 -0.00162383 -0.0108328 0.00317582 -0.00222991 -0.0130367 0.00379078 -0.0029122 -0.0153603 0.00443473 -0.00365552 -0.0177744 0.00509792 -0.0044464 -0.0202564 0.00577324 -0.00527394 -0.0227893 0.00645577 -0.00612984 -0.0253608 0.00714226 -0.00296357 -0.0126089 0.209534 0.249806 0.276713 0.293155 0.303547 0.309303 0.310874 0.308115 0.300489 0.28712 0.268472 0.245143 0.218513 0.189741 0.159688 0.128431 0.00310653 0.0129668 -0.206984 -0.246504 -0.272538 -0.288759 -0.298771 -0.304084 -0.305147 -0.30172 -0.293349 -0.279761 -0.260785 -0.237379 -0.210731 -0.181953 -0.15188 -0.120523 0 0.0669199 -0.0305399 -7.11469e-05 0.945901 0.0256049 0.0743541 -0.314782 3.74033e-07 -1.86712e-09 0.0171473 -0.311938"/>
  </keyframe>
</mujoco>
