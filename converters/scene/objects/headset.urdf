<!-- headset: over-ear headphones standing on their ear cups, a 12 cm top band, two sliders, 9 cm ear cups with cushions; 20 x 9 x 19 cm, 250 g -->
<robot name="headset">
  <link name="grasp_band">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.124 0.03 0.008"/></geometry>
      <material name="band_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="3.21e-06" ixy="0" ixz="0" iyy="5.15e-05" iyz="0" izz="5.43e-05"/>
    </inertial>
  </link>
  <link name="slider_left">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.008 0.028 0.094"/></geometry>
      <material name="slider_silver"><color rgba="0.6 0.6 0.62 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="1.6e-05" ixy="0" ixz="0" iyy="1.48e-05" iyz="0" izz="1.41e-06"/>
    </inertial>
  </link>
  <link name="slider_right">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.008 0.028 0.094"/></geometry>
      <material name="slider_silver"><color rgba="0.6 0.6 0.62 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="1.6e-05" ixy="0" ixz="0" iyy="1.48e-05" iyz="0" izz="1.41e-06"/>
    </inertial>
  </link>
  <link name="cup_left">
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.045" length="0.03"/></geometry>
      <material name="cup_grey"><color rgba="0.2 0.2 0.22 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <mass value="0.07"/>
      <inertia ixx="4.07e-05" ixy="0" ixz="0" iyy="4.07e-05" iyz="0" izz="7.09e-05"/>
    </inertial>
  </link>
  <link name="cup_right">
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.045" length="0.03"/></geometry>
      <material name="cup_grey"><color rgba="0.2 0.2 0.22 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <mass value="0.07"/>
      <inertia ixx="4.07e-05" ixy="0" ixz="0" iyy="4.07e-05" iyz="0" izz="7.09e-05"/>
    </inertial>
  </link>
  <link name="cushion_left">
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.04" length="0.018"/></geometry>
      <material name="cushion_black"><color rgba="0.04 0.04 0.04 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <mass value="0.015"/>
      <inertia ixx="6.4e-06" ixy="0" ixz="0" iyy="6.4e-06" iyz="0" izz="1.2e-05"/>
    </inertial>
  </link>
  <link name="cushion_right">
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.04" length="0.018"/></geometry>
      <material name="cushion_black"><color rgba="0.04 0.04 0.04 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <mass value="0.015"/>
      <inertia ixx="6.4e-06" ixy="0" ixz="0" iyy="6.4e-06" iyz="0" izz="1.2e-05"/>
    </inertial>
  </link>
  <joint name="grasp_band_to_slider_left" type="fixed">
    <parent link="grasp_band"/>
    <child link="slider_left"/>
    <origin xyz="-0.0725 0 -0.049" rpy="0 0.271 0"/>
  </joint>
  <joint name="grasp_band_to_slider_right" type="fixed">
    <parent link="grasp_band"/>
    <child link="slider_right"/>
    <origin xyz="0.0725 0 -0.049" rpy="0 -0.271 0"/>
  </joint>
  <joint name="grasp_band_to_cup_left" type="fixed">
    <parent link="grasp_band"/>
    <child link="cup_left"/>
    <origin xyz="-0.085 0 -0.139" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_band_to_cup_right" type="fixed">
    <parent link="grasp_band"/>
    <child link="cup_right"/>
    <origin xyz="0.085 0 -0.139" rpy="0 0 0"/>
  </joint>
  <joint name="cup_left_to_cushion_left" type="fixed">
    <parent link="cup_left"/>
    <child link="cushion_left"/>
    <origin xyz="0.024 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="cup_right_to_cushion_right" type="fixed">
    <parent link="cup_right"/>
    <child link="cushion_right"/>
    <origin xyz="-0.024 0 0" rpy="0 0 0"/>
  </joint>
</robot>
