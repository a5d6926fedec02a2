<!-- mouse: a small travel mouse, 9 x 5 cm base, low shell, scroll wheel; 3 cm tall; 57 g -->
<robot name="mouse">
  <link name="base">
    <visual>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <geometry><box size="0.09 0.05 0.015"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <mass value="0.035"/>
      <inertia ixx="7.94792e-06" ixy="0" ixz="0" iyy="2.42813e-05" iyz="0" izz="3.09167e-05"/>
    </inertial>
  </link>
  <link name="shell">
    <visual>
      <origin xyz="0 0 0.015" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.015" length="0.08"/></geometry>
      <material name="shell_blue"><color rgba="0.2 0.45 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.25e-06" ixy="0" ixz="-5.84259e-22" iyy="1.17917e-05" iyz="0" izz="1.17917e-05"/>
    </inertial>
  </link>
  <link name="wheel">
    <visual>
      <origin xyz="0.022 0 0.029" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.004" length="0.005"/></geometry>
      <material name="dark_grey"><color rgba="0.25 0.25 0.27 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.022 0 0.029" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.21667e-08" ixy="0" ixz="0" iyy="1.6e-08" iyz="-2.34724e-25" izz="1.21667e-08"/>
    </inertial>
  </link>
  <joint name="base_to_shell" type="fixed">
    <parent link="base"/>
    <child link="shell"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="base_to_wheel" type="fixed">
    <parent link="base"/>
    <child link="wheel"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
