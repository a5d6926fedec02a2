<!-- pen: a ballpoint pen lying flat, 14 cm long, 1 cm across (barrel, tip, end cap, clip); 10 g -->
<robot name="pen">
  <link name="barrel">
    <visual>
      <origin xyz="0 0 0.005" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.005" length="0.115"/></geometry>
      <material name="barrel_blue"><color rgba="0.1 0.2 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 1.5708 0"/>
      <mass value="0.007"/>
      <inertia ixx="7.76e-06" ixy="0" ixz="0" iyy="7.76e-06" iyz="0" izz="8.75e-08"/>
    </inertial>
  </link>
  <link name="tip">
    <visual>
      <origin xyz="0.0075 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0025" length="0.015"/></geometry>
      <material name="tip_silver"><color rgba="0.65 0.65 0.68 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0075 0 0" rpy="0 1.5708 0"/>
      <mass value="0.001"/>
      <inertia ixx="2.03e-08" ixy="0" ixz="0" iyy="2.03e-08" iyz="0" izz="3.13e-09"/>
    </inertial>
  </link>
  <link name="end_cap">
    <visual>
      <origin xyz="-0.005 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0045" length="0.01"/></geometry>
      <material name="cap_dark_blue"><color rgba="0.05 0.1 0.4 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.005 0 0" rpy="0 1.5708 0"/>
      <mass value="0.001"/>
      <inertia ixx="1.34e-08" ixy="0" ixz="0" iyy="1.34e-08" iyz="0" izz="1.01e-08"/>
    </inertial>
  </link>
  <link name="clip">
    <visual>
      <origin xyz="0.0175 0 0.00075" rpy="0 0 0"/>
      <geometry><box size="0.035 0.003 0.0015"/></geometry>
      <material name="clip_chrome"><color rgba="0.8 0.8 0.82 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0175 0 0.00075" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="9.38e-10" ixy="0" ixz="0" iyy="1.02e-07" iyz="0" izz="1.03e-07"/>
    </inertial>
  </link>
  <joint name="barrel_to_tip" type="fixed">
    <parent link="barrel"/>
    <child link="tip"/>
    <origin xyz="0.0575 0 0.005" rpy="0 0 0"/>
  </joint>
  <joint name="barrel_to_end_cap" type="fixed">
    <parent link="barrel"/>
    <child link="end_cap"/>
    <origin xyz="-0.0575 0 0.005" rpy="0 0 0"/>
  </joint>
  <joint name="barrel_to_clip" type="fixed">
    <parent link="barrel"/>
    <child link="clip"/>
    <origin xyz="-0.05 0 0.01" rpy="0 0 0"/>
  </joint>
</robot>
