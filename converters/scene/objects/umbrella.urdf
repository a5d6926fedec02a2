<!-- umbrella: a folded travel umbrella lying down, 5 cm x 22 cm canopy with a strap, 3 cm x 9 cm handle, metal tip; 34 cm long, 318 g -->
<robot name="umbrella">
  <link name="canopy">
    <visual>
      <origin xyz="0 0 0.025" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.025" length="0.22"/></geometry>
      <material name="canopy_navy"><color rgba="0.1 0.12 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 1.5708 0"/>
      <mass value="0.22"/>
      <inertia ixx="0.000922" ixy="0" ixz="0" iyy="0.000922" iyz="0" izz="6.88e-05"/>
    </inertial>
  </link>
  <link name="strap">
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0255" length="0.02"/></geometry>
      <material name="strap_black"><color rgba="0.05 0.05 0.06 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <mass value="0.005"/>
      <inertia ixx="9.79e-07" ixy="0" ixz="0" iyy="9.79e-07" iyz="0" izz="1.63e-06"/>
    </inertial>
  </link>
  <link name="grasp_handle">
    <visual>
      <origin xyz="-0.045 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.015" length="0.09"/></geometry>
      <material name="handle_black"><color rgba="0.1 0.09 0.08 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.045 0 0" rpy="0 1.5708 0"/>
      <mass value="0.09"/>
      <inertia ixx="6.58e-05" ixy="0" ixz="0" iyy="6.58e-05" iyz="0" izz="1.01e-05"/>
    </inertial>
  </link>
  <link name="tip">
    <visual>
      <origin xyz="0.0125 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.004" length="0.025"/></geometry>
      <material name="tip_metal"><color rgba="0.7 0.7 0.72 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0125 0 0" rpy="0 1.5708 0"/>
      <mass value="0.003"/>
      <inertia ixx="1.68e-07" ixy="0" ixz="0" iyy="1.68e-07" iyz="0" izz="2.4e-08"/>
    </inertial>
  </link>
  <joint name="canopy_to_strap" type="fixed">
    <parent link="canopy"/>
    <child link="strap"/>
    <origin xyz="0.04 0 0.025" rpy="0 0 0"/>
  </joint>
  <joint name="canopy_to_grasp_handle" type="fixed">
    <parent link="canopy"/>
    <child link="grasp_handle"/>
    <origin xyz="-0.11 0 0.025" rpy="0 0 0"/>
  </joint>
  <joint name="canopy_to_tip" type="fixed">
    <parent link="canopy"/>
    <child link="tip"/>
    <origin xyz="0.11 0 0.025" rpy="0 0 0"/>
  </joint>
</robot>
