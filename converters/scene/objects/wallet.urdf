<!-- wallet: a folded leather wallet lying flat, 11.5 x 9 x 1.8 cm, with a snap flap; 116 g -->
<robot name="wallet">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.009" rpy="0 0 0"/>
      <geometry><box size="0.115 0.09 0.018"/></geometry>
      <material name="leather_brown"><color rgba="0.36 0.2 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.009" rpy="0 0 0"/>
      <mass value="0.11"/>
      <inertia ixx="7.72e-05" ixy="0" ixz="0" iyy="0.000124" iyz="0" izz="0.000195"/>
    </inertial>
  </link>
  <link name="flap">
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><box size="0.03 0.06 0.002"/></geometry>
      <material name="leather_dark"><color rgba="0.26 0.14 0.07 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1.5e-06" ixy="0" ixz="0" iyy="3.77e-07" iyz="0" izz="1.88e-06"/>
    </inertial>
  </link>
  <link name="snap">
    <visual>
      <origin xyz="0 0 0.00075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.0015"/></geometry>
      <material name="snap_brass"><color rgba="0.75 0.68 0.45 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.00075" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="6.44e-09" ixy="0" ixz="0" iyy="6.44e-09" iyz="0" izz="1.25e-08"/>
    </inertial>
  </link>
  <joint name="body_to_flap" type="fixed">
    <parent link="body"/>
    <child link="flap"/>
    <origin xyz="0.0425 0 0.018" rpy="0 0 0"/>
  </joint>
  <joint name="flap_to_snap" type="fixed">
    <parent link="flap"/>
    <child link="snap"/>
    <origin xyz="0.003 0 0.002" rpy="0 0 0"/>
  </joint>
</robot>
