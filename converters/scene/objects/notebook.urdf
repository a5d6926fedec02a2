<!-- notebook: a spiral notebook, 21 x 15 x 1.5 cm (pages between two covers, a wire spiral along one edge); 260 g -->
<robot name="notebook">
  <link name="pages">
    <visual>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <geometry><box size="0.205 0.145 0.013"/></geometry>
      <material name="paper_white"><color rgba="0.96 0.95 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <mass value="0.22"/>
      <inertia ixx="0.000389" ixy="0" ixz="0" iyy="0.000774" iyz="0" izz="0.00116"/>
    </inertial>
  </link>
  <link name="cover_bottom">
    <visual>
      <origin xyz="0 0 0.0005" rpy="0 0 0"/>
      <geometry><box size="0.21 0.15 0.001"/></geometry>
      <material name="cover_blue"><color rgba="0.12 0.2 0.45 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0005" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.81e-05" ixy="0" ixz="0" iyy="5.51e-05" iyz="0" izz="8.32e-05"/>
    </inertial>
  </link>
  <link name="cover_top">
    <visual>
      <origin xyz="0 0 0.0145" rpy="0 0 0"/>
      <geometry><box size="0.21 0.15 0.001"/></geometry>
      <material name="cover_blue"><color rgba="0.12 0.2 0.45 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0145" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.81e-05" ixy="0" ixz="0" iyy="5.51e-05" iyz="0" izz="8.32e-05"/>
    </inertial>
  </link>
  <link name="spiral">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0065" length="0.15"/></geometry>
      <material name="wire_silver"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.89e-05" ixy="0" ixz="0" iyy="1.89e-05" iyz="0" izz="2.11e-07"/>
    </inertial>
  </link>
  <joint name="pages_to_cover_bottom" type="fixed">
    <parent link="pages"/>
    <child link="cover_bottom"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="pages_to_cover_top" type="fixed">
    <parent link="pages"/>
    <child link="cover_top"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="pages_to_spiral" type="fixed">
    <parent link="pages"/>
    <child link="spiral"/>
    <origin xyz="-0.0985 0 0.0075" rpy="0 0 0"/>
  </joint>
</robot>
