<!-- mouse: a large ergonomic mouse, 12 x 7 cm base, high shell, thumb rest, scroll wheel; 118 g -->
<robot name="mouse">
  <link name="base">
    <visual>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <geometry><box size="0.12 0.07 0.022"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <mass value="0.07"/>
      <inertia ixx="3.14067e-05" ixy="0" ixz="0" iyy="8.68233e-05" iyz="0" izz="0.000112583"/>
    </inertial>
  </link>
  <link name="shell">
    <visual>
      <origin xyz="0 0 0.022" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.025" length="0.11"/></geometry>
      <material name="shell_grey"><color rgba="0.35 0.35 0.38 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.022" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1.25e-05" ixy="0" ixz="-2.087e-21" iyy="4.65833e-05" iyz="0" izz="4.65833e-05"/>
    </inertial>
  </link>
  <link name="thumb_rest">
    <visual>
      <origin xyz="-0.01 0.039 0.004" rpy="0 0 0"/>
      <geometry><box size="0.06 0.012 0.008"/></geometry>
      <material name="rest_grey"><color rgba="0.5 0.5 0.52 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.01 0.039 0.004" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="8.66667e-08" ixy="0" ixz="0" iyy="1.52667e-06" iyz="0" izz="1.56e-06"/>
    </inertial>
  </link>
  <link name="wheel">
    <visual>
      <origin xyz="0.03 0 0.045" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.006" length="0.008"/></geometry>
      <material name="wheel_silver"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.03 0 0.045" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="4.3e-08" ixy="0" ixz="0" iyy="5.4e-08" iyz="-6.73556e-25" izz="4.3e-08"/>
    </inertial>
  </link>
  <joint name="base_to_shell" type="fixed">
    <parent link="base"/>
    <child link="shell"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="base_to_thumb_rest" type="fixed">
    <parent link="base"/>
    <child link="thumb_rest"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="base_to_wheel" type="fixed">
    <parent link="base"/>
    <child link="wheel"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
