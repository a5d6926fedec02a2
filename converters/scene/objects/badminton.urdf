<!-- badminton: a shuttlecock lying on its side, 2.5 cm cork, 6 cm stepped skirt (three cylinders) tilted 19 degrees; 9.5 x 6 x 6.6 cm as it lies, 5 g -->
<robot name="badminton">
  <link name="cork">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0125"/></geometry>
      <material name="cork_tan"><color rgba="0.85 0.7 0.5 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0025"/>
      <inertia ixx="1.56e-07" ixy="0" ixz="0" iyy="1.56e-07" iyz="0" izz="1.56e-07"/>
    </inertial>
  </link>
  <link name="band">
    <visual>
      <origin xyz="0.01 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0135" length="0.004"/></geometry>
      <material name="band_red"><color rgba="0.8 0.1 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 1.5708 0"/>
      <mass value="0.0002"/>
      <inertia ixx="9.38e-09" ixy="0" ixz="0" iyy="9.38e-09" iyz="0" izz="1.82e-08"/>
    </inertial>
  </link>
  <link name="skirt">
    <visual>
      <origin xyz="0.022 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.015" length="0.02"/></geometry>
      <material name="feather_white"><color rgba="0.97 0.97 0.95 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.042 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.022" length="0.02"/></geometry>
      <material name="feather_white"><color rgba="0.97 0.97 0.95 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0645 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.03" length="0.025"/></geometry>
      <material name="feather_white"><color rgba="0.97 0.97 0.95 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0533481 0 0" rpy="0 0 0"/>
      <mass value="0.0025"/>
      <inertia ixx="8.84e-07" ixy="0" ixz="-1.21e-12" iyy="1.13e-06" iyz="0" izz="1.13e-06"/>
    </inertial>
  </link>
  <joint name="cork_to_band" type="fixed">
    <parent link="cork"/>
    <child link="band"/>
    <origin xyz="0 0 0" rpy="0 -0.33 0"/>
  </joint>
  <joint name="cork_to_skirt" type="fixed">
    <parent link="cork"/>
    <child link="skirt"/>
    <origin xyz="0 0 0" rpy="0 -0.33 0"/>
  </joint>
</robot>
