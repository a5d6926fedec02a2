<!-- knife: a table knife lying flat, all steel, 10 cm handle, 10 cm blade with a rounded end; 21 cm long; 80 g -->
<robot name="knife">
  <link name="grasp_handle">
    <visual>
      <origin xyz="0 0 0.004" rpy="0 0 0"/>
      <geometry><box size="0.1 0.016 0.008"/></geometry>
      <material name="steel_bright"><color rgba="0.8 0.8 0.82 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.004" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.33333e-06" ixy="0" ixz="0" iyy="4.19333e-05" iyz="0" izz="4.27333e-05"/>
    </inertial>
  </link>
  <link name="blade">
    <visual>
      <origin xyz="0.095 0 0.001" rpy="0 0 0"/>
      <geometry><box size="0.09 0.02 0.002"/></geometry>
      <material name="steel_matt"><color rgba="0.65 0.66 0.68 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.14 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.002"/></geometry>
      <material name="steel_matt"><color rgba="0.65 0.66 0.68 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.101687 0 0.001" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="9.72851e-07" ixy="0" ixz="0" iyy="2.50482e-05" iyz="0" izz="2.60011e-05"/>
    </inertial>
  </link>
  <joint name="grasp_handle_to_blade" type="fixed">
    <parent link="grasp_handle"/>
    <child link="blade"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
