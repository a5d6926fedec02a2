<!-- badminton: a feather shuttlecock standing on its cork, 6.6 cm skirt in three steps; 8.5 cm tall; 5 g -->
<robot name="badminton">
  <link name="cork">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><sphere radius="0.0125"/></geometry>
      <material name="cork_white"><color rgba="0.93 0.92 0.88 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.0025"/>
      <inertia ixx="1.5625e-07" ixy="0" ixz="0" iyy="1.5625e-07" iyz="0" izz="1.5625e-07"/>
    </inertial>
  </link>
  <link name="band">
    <visual>
      <origin xyz="0 0 0.0205" rpy="0 0 0"/>
      <geometry><cylinder radius="0.013" length="0.005"/></geometry>
      <material name="band_red"><color rgba="0.75 0.1 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0205" rpy="0 0 0"/>
      <mass value="0.0002"/>
      <inertia ixx="8.86667e-09" ixy="0" ixz="0" iyy="8.86667e-09" iyz="0" izz="1.69e-08"/>
    </inertial>
  </link>
  <link name="skirt">
    <visual>
      <origin xyz="0 0 0.033" rpy="0 0 0"/>
      <geometry><cylinder radius="0.016" length="0.02"/></geometry>
      <material name="feather_white"><color rgba="0.98 0.98 0.96 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.053" rpy="0 0 0"/>
      <geometry><cylinder radius="0.023" length="0.02"/></geometry>
      <material name="feather_white"><color rgba="0.98 0.98 0.96 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.074" rpy="0 0 0"/>
      <geometry><cylinder radius="0.031" length="0.022"/></geometry>
      <material name="feather_white"><color rgba="0.98 0.98 0.96 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0622715" rpy="0 0 0"/>
      <mass value="0.0023"/>
      <inertia ixx="1.02302e-06" ixy="0" ixz="0" iyy="1.02302e-06" iyz="0" izz="8.49811e-07"/>
    </inertial>
  </link>
  <joint name="cork_to_band" type="fixed">
    <parent link="cork"/>
    <child link="band"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="cork_to_skirt" type="fixed">
    <parent link="cork"/>
    <child link="skirt"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
