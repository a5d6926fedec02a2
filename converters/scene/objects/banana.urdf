<!-- banana: six 3 cm segments (radius 1.1 to 1.8 cm) curving 11 degrees each, and a stem; 16 x 12 x 3.6 cm as it lies, 122 g -->
<robot name="banana">
  <link name="segment_1">
    <visual>
      <origin xyz="0.015 0 0.011" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.011" length="0.03"/></geometry>
      <material name="banana_tip"><color rgba="0.78 0.78 0.28 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.015 0 0.011" rpy="0 1.5708 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.05e-06" ixy="0" ixz="0" iyy="1.05e-06" iyz="0" izz="6.05e-07"/>
    </inertial>
  </link>
  <link name="segment_2">
    <visual>
      <origin xyz="0.015 0 0.016" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.016" length="0.03"/></geometry>
      <material name="banana_peel"><color rgba="0.96 0.84 0.27 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.015 0 0.016" rpy="0 1.5708 0"/>
      <mass value="0.022"/>
      <inertia ixx="3.06e-06" ixy="0" ixz="0" iyy="3.06e-06" iyz="0" izz="2.82e-06"/>
    </inertial>
  </link>
  <link name="segment_3">
    <visual>
      <origin xyz="0.015 0 0.018" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.018" length="0.03"/></geometry>
      <material name="banana_peel"><color rgba="0.96 0.84 0.27 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.015 0 0.018" rpy="0 1.5708 0"/>
      <mass value="0.028"/>
      <inertia ixx="4.37e-06" ixy="0" ixz="0" iyy="4.37e-06" iyz="0" izz="4.54e-06"/>
    </inertial>
  </link>
  <link name="segment_4">
    <visual>
      <origin xyz="0.015 0 0.018" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.018" length="0.03"/></geometry>
      <material name="banana_peel"><color rgba="0.96 0.84 0.27 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.015 0 0.018" rpy="0 1.5708 0"/>
      <mass value="0.028"/>
      <inertia ixx="4.37e-06" ixy="0" ixz="0" iyy="4.37e-06" iyz="0" izz="4.54e-06"/>
    </inertial>
  </link>
  <link name="segment_5">
    <visual>
      <origin xyz="0.015 0 0.016" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.016" length="0.03"/></geometry>
      <material name="banana_peel"><color rgba="0.96 0.84 0.27 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.015 0 0.016" rpy="0 1.5708 0"/>
      <mass value="0.022"/>
      <inertia ixx="3.06e-06" ixy="0" ixz="0" iyy="3.06e-06" iyz="0" izz="2.82e-06"/>
    </inertial>
  </link>
  <link name="segment_6">
    <visual>
      <origin xyz="0.015 0 0.011" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.011" length="0.03"/></geometry>
      <material name="banana_tip"><color rgba="0.78 0.78 0.28 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.015 0 0.011" rpy="0 1.5708 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.05e-06" ixy="0" ixz="0" iyy="1.05e-06" iyz="0" izz="6.05e-07"/>
    </inertial>
  </link>
  <link name="stem">
    <visual>
      <origin xyz="0.01 0 0.011" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.004" length="0.02"/></geometry>
      <material name="banana_stem"><color rgba="0.45 0.38 0.18 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.01 0 0.011" rpy="0 1.5708 0"/>
      <mass value="0.002"/>
      <inertia ixx="7.47e-08" ixy="0" ixz="0" iyy="7.47e-08" iyz="0" izz="1.6e-08"/>
    </inertial>
  </link>
  <joint name="segment_1_to_segment_2" type="fixed">
    <parent link="segment_1"/>
    <child link="segment_2"/>
    <origin xyz="0.03 0 0" rpy="0 0 0.2"/>
  </joint>
  <joint name="segment_2_to_segment_3" type="fixed">
    <parent link="segment_2"/>
    <child link="segment_3"/>
    <origin xyz="0.03 0 0" rpy="0 0 0.2"/>
  </joint>
  <joint name="segment_3_to_segment_4" type="fixed">
    <parent link="segment_3"/>
    <child link="segment_4"/>
    <origin xyz="0.03 0 0" rpy="0 0 0.2"/>
  </joint>
  <joint name="segment_4_to_segment_5" type="fixed">
    <parent link="segment_4"/>
    <child link="segment_5"/>
    <origin xyz="0.03 0 0" rpy="0 0 0.2"/>
  </joint>
  <joint name="segment_5_to_segment_6" type="fixed">
    <parent link="segment_5"/>
    <child link="segment_6"/>
    <origin xyz="0.03 0 0" rpy="0 0 0.2"/>
  </joint>
  <joint name="segment_6_to_stem" type="fixed">
    <parent link="segment_6"/>
    <child link="stem"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/>
  </joint>
</robot>
