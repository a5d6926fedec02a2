<!-- paper: a DL envelope lying flat, 22 x 11 x 0.3 cm, the flap on top; 9 g -->
<robot name="paper">
  <link name="envelope">
    <visual>
      <origin xyz="0 0 0.0015" rpy="0 0 0"/>
      <geometry><box size="0.22 0.11 0.003"/></geometry>
      <material name="envelope_white"><color rgba="0.95 0.94 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0015" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="8.07267e-06" ixy="0" ixz="0" iyy="3.22727e-05" iyz="0" izz="4.03333e-05"/>
    </inertial>
  </link>
  <link name="flap">
    <visual>
      <origin xyz="0 0.035 0.0031" rpy="0 0 0"/>
      <geometry><box size="0.22 0.04 0.0002"/></geometry>
      <material name="flap_cream"><color rgba="0.88 0.85 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0.035 0.0031" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1.33337e-07" ixy="0" ixz="0" iyy="4.03334e-06" iyz="0" izz="4.16667e-06"/>
    </inertial>
  </link>
  <link name="stamp">
    <visual>
      <origin xyz="0.09 -0.035 0.0031" rpy="0 0 0"/>
      <geometry><box size="0.02 0.024 0.0002"/></geometry>
      <material name="stamp_red"><color rgba="0.75 0.15 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.09 -0.035 0.0031" rpy="0 0 0"/>
      <mass value="0.0002"/>
      <inertia ixx="9.60067e-09" ixy="0" ixz="0" iyy="6.66733e-09" iyz="0" izz="1.62667e-08"/>
    </inertial>
  </link>
  <joint name="envelope_to_flap" type="fixed">
    <parent link="envelope"/>
    <child link="flap"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="envelope_to_stamp" type="fixed">
    <parent link="envelope"/>
    <child link="stamp"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
