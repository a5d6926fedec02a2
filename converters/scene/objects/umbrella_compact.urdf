<!-- umbrella: a compact umbrella lying down, 5.6 cm x 17 cm canopy with a strap, 3.2 x 6 cm handle; 24 cm long; 265 g -->
<robot name="umbrella">
  <link name="canopy">
    <visual>
      <origin xyz="0 0 0.028" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.028" length="0.17"/></geometry>
      <material name="canopy_red"><color rgba="0.75 0.12 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.028" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="7.84e-05" ixy="0" ixz="-2.70933e-20" iyy="0.000520867" iyz="0" izz="0.000520867"/>
    </inertial>
  </link>
  <link name="strap">
    <visual>
      <origin xyz="0.02 0 0.028" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0285" length="0.015"/></geometry>
      <material name="strap_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.02 0 0.028" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="2.03063e-06" ixy="0" ixz="5.64294e-23" iyy="1.10906e-06" iyz="0" izz="1.10906e-06"/>
    </inertial>
  </link>
  <link name="grasp_handle">
    <visual>
      <origin xyz="-0.115 0 0.028" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.016" length="0.06"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.115 0 0.028" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="7.68e-06" ixy="0" ixz="-8.6705e-22" iyy="2.184e-05" iyz="0" izz="2.184e-05"/>
    </inertial>
  </link>
  <joint name="canopy_to_strap" type="fixed">
    <parent link="canopy"/>
    <child link="strap"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="canopy_to_grasp_handle" type="fixed">
    <parent link="canopy"/>
    <child link="grasp_handle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
