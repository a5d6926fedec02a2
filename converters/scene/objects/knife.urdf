<!-- knife: a kitchen knife lying flat, 11 cm handle, bolster, 18 x 3.5 cm blade; 30 cm long, 145 g -->
<robot name="knife">
  <link name="grasp_handle">
    <visual>
      <origin xyz="0 0 0.009" rpy="0 0 0"/>
      <geometry><box size="0.11 0.022 0.018"/></geometry>
      <material name="handle_black"><color rgba="0.08 0.06 0.05 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.009" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="3.37e-06" ixy="0" ixz="0" iyy="5.18e-05" iyz="0" izz="5.24e-05"/>
    </inertial>
  </link>
  <link name="bolster">
    <visual>
      <origin xyz="0.005 0 0" rpy="0 0 0"/>
      <geometry><box size="0.01 0.024 0.016"/></geometry>
      <material name="steel_satin"><color rgba="0.6 0.6 0.63 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.005 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.04e-06" ixy="0" ixz="0" iyy="4.45e-07" iyz="0" izz="8.45e-07"/>
    </inertial>
  </link>
  <link name="blade">
    <visual>
      <origin xyz="0.09 0.005 0" rpy="0 0 0"/>
      <geometry><box size="0.18 0.035 0.002"/></geometry>
      <material name="steel_polished"><color rgba="0.82 0.82 0.84 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.09 0.005 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="8.19e-06" ixy="0" ixz="0" iyy="0.000216" iyz="0" izz="0.000224"/>
    </inertial>
  </link>
  <joint name="grasp_handle_to_bolster" type="fixed">
    <parent link="grasp_handle"/>
    <child link="bolster"/>
    <origin xyz="0.055 0 0.009" rpy="0 0 0"/>
  </joint>
  <joint name="bolster_to_blade" type="fixed">
    <parent link="bolster"/>
    <child link="blade"/>
    <origin xyz="0.01 0 0" rpy="0 0 0"/>
  </joint>
</robot>
