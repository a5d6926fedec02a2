<!-- watch: a digital sports watch lying face up, 4 x 3.6 x 1.3 cm case, screen, 24 cm rubber strap; 52 g -->
<robot name="watch">
  <link name="strap">
    <visual>
      <origin xyz="0 0 0.002" rpy="0 0 0"/>
      <geometry><box size="0.022 0.24 0.004"/></geometry>
      <material name="strap_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.002" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="9.60267e-05" ixy="0" ixz="0" iyy="8.33333e-07" iyz="0" izz="9.68067e-05"/>
    </inertial>
  </link>
  <link name="case">
    <visual>
      <origin xyz="0 0 0.0065" rpy="0 0 0"/>
      <geometry><box size="0.04 0.036 0.013"/></geometry>
      <material name="case_grey"><color rgba="0.3 0.3 0.33 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0065" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.6625e-06" ixy="0" ixz="0" iyy="4.4225e-06" iyz="0" izz="7.24e-06"/>
    </inertial>
  </link>
  <link name="screen">
    <visual>
      <origin xyz="0 0 0.01325" rpy="0 0 0"/>
      <geometry><box size="0.03 0.026 0.0005"/></geometry>
      <material name="lcd"><color rgba="0.55 0.62 0.55 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.01325" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="5.63542e-08" ixy="0" ixz="0" iyy="7.50208e-08" iyz="0" izz="1.31333e-07"/>
    </inertial>
  </link>
  <link name="buttons">
    <visual>
      <origin xyz="0.0215 -0.009 0.0065" rpy="0 0 0"/>
      <geometry><box size="0.003 0.006 0.004"/></geometry>
      <material name="button_red"><color rgba="0.8 0.15 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0215 0.009 0.0065" rpy="0 0 0"/>
      <geometry><box size="0.003 0.006 0.004"/></geometry>
      <material name="button_red"><color rgba="0.8 0.15 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0215 0 0.0065" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="8.53333e-08" ixy="0" ixz="0" iyy="2.08333e-09" iyz="0" izz="8.475e-08"/>
    </inertial>
  </link>
  <joint name="strap_to_case" type="fixed">
    <parent link="strap"/>
    <child link="case"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="strap_to_screen" type="fixed">
    <parent link="strap"/>
    <child link="screen"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="strap_to_buttons" type="fixed">
    <parent link="strap"/>
    <child link="buttons"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
