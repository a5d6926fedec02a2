<!-- mobile phone: a smartphone lying screen up, 14.6 x 7.1 x 0.8 cm, with a side button; 170 g -->
<robot name="mobile phone">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.0039" rpy="0 0 0"/>
      <geometry><box size="0.146 0.071 0.0078"/></geometry>
      <material name="aluminium_grey"><color rgba="0.22 0.22 0.24 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0039" rpy="0 0 0"/>
      <mass value="0.165"/>
      <inertia ixx="7.02e-05" ixy="0" ixz="0" iyy="0.000294" iyz="0" izz="0.000362"/>
    </inertial>
  </link>
  <link name="screen">
    <visual>
      <origin xyz="0 0 0.0002" rpy="0 0 0"/>
      <geometry><box size="0.14 0.065 0.0004"/></geometry>
      <material name="glass_black"><color rgba="0.02 0.03 0.06 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0002" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="1.41e-06" ixy="0" ixz="0" iyy="6.53e-06" iyz="0" izz="7.94e-06"/>
    </inertial>
  </link>
  <link name="button">
    <visual>
      <origin xyz="0 0.001 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.002 0.003"/></geometry>
      <material name="button_grey"><color rgba="0.5 0.5 0.52 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0.001 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1.08e-09" ixy="0" ixz="0" iyy="3.41e-08" iyz="0" izz="3.37e-08"/>
    </inertial>
  </link>
  <joint name="body_to_screen" type="fixed">
    <parent link="body"/>
    <child link="screen"/>
    <origin xyz="0 0 0.0078" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_button" type="fixed">
    <parent link="body"/>
    <child link="button"/>
    <origin xyz="0.02 0.0355 0.0039" rpy="0 0 0"/>
  </joint>
</robot>
