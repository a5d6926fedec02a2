<!-- apple: a sphere of radius 4 cm with a tilted stem; 8 cm across, 9 cm tall, 181 g -->
<robot name="apple">
  <link name="fruit">
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
      <material name="apple_red"><color rgba="0.75 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.18"/>
      <inertia ixx="0.000115" ixy="0" ixz="0" iyy="0.000115" iyz="0" izz="0.000115"/>
    </inertial>
  </link>
  <link name="stem">
    <visual>
      <origin xyz="0 0 0.0035" rpy="0.3 0 0"/>
      <geometry><cylinder radius="0.002" length="0.015"/></geometry>
      <material name="stem_brown"><color rgba="0.4 0.26 0.13 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0035" rpy="0.3 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="9.87e-09" ixy="0" ixz="0" iyy="9.87e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <joint name="fruit_to_stem" type="fixed">
    <parent link="fruit"/>
    <child link="stem"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
</robot>
