<!-- mouse: a computer mouse, 11 x 6 cm base, rounded shell and scroll wheel on top; 4.3 cm tall, 87 g -->
<robot name="mouse">
  <link name="base">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.11 0.06 0.02"/></geometry>
      <material name="base_grey"><color rgba="0.15 0.15 0.17 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="6.25e-05" iyz="0" izz="7.85e-05"/>
    </inertial>
  </link>
  <link name="shell">
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.02" length="0.1"/></geometry>
      <material name="shell_black"><color rgba="0.05 0.05 0.05 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <mass value="0.025"/>
      <inertia ixx="2.33e-05" ixy="0" ixz="0" iyy="2.33e-05" iyz="0" izz="5e-06"/>
    </inertial>
  </link>
  <link name="wheel">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.005" length="0.006"/></geometry>
      <material name="wheel_rubber"><color rgba="0.4 0.4 0.4 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.85e-08" ixy="0" ixz="0" iyy="1.85e-08" iyz="0" izz="2.5e-08"/>
    </inertial>
  </link>
  <joint name="base_to_shell" type="fixed">
    <parent link="base"/>
    <child link="shell"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="shell_to_wheel" type="fixed">
    <parent link="shell"/>
    <child link="wheel"/>
    <origin xyz="0.03 0 0.018" rpy="0 0 0"/>
  </joint>
</robot>
