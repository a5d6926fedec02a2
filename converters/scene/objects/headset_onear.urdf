<!-- headset: on-ear headphones standing on their 6.5 cm ear cups, a thin band; 160 g -->
<robot name="headset">
  <link name="grasp_band">
    <visual>
      <origin xyz="0 0 0.154" rpy="0 0 0"/>
      <geometry><box size="0.162 0.028 0.008"/></geometry>
      <material name="band_white"><color rgba="0.9 0.9 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.154" rpy="0 0 0"/>
      <mass value="0.032"/>
      <inertia ixx="2.26133e-06" ixy="0" ixz="0" iyy="7.01547e-05" iyz="0" izz="7.20747e-05"/>
    </inertial>
  </link>
  <link name="sliders">
    <visual>
      <origin xyz="-0.074 0 0.09125" rpy="0 0 0"/>
      <geometry><box size="0.006 0.024 0.1175"/></geometry>
      <material name="slider_steel"><color rgba="0.65 0.65 0.68 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.074 0 0.09125" rpy="0 0 0"/>
      <geometry><box size="0.006 0.024 0.1175"/></geometry>
      <material name="slider_steel"><color rgba="0.65 0.65 0.68 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.09125" rpy="0 0 0"/>
      <mass value="0.016"/>
      <inertia ixx="1.91763e-05" ixy="0" ixz="0" iyy="0.000106072" iyz="0" izz="8.8432e-05"/>
    </inertial>
  </link>
  <link name="cups">
    <visual>
      <origin xyz="-0.066 0 0.0325" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0325" length="0.022"/></geometry>
      <material name="cups_blue"><color rgba="0.2 0.4 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.066 0 0.0325" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0325" length="0.022"/></geometry>
      <material name="cups_blue"><color rgba="0.2 0.4 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0325" rpy="0 0 0"/>
      <mass value="0.088"/>
      <inertia ixx="4.6475e-05" ixy="0" ixz="1.20555e-21" iyy="0.000410115" iyz="0" izz="0.000410115"/>
    </inertial>
  </link>
  <link name="cushions">
    <visual>
      <origin xyz="-0.047 0 0.0325" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0286" length="0.016"/></geometry>
      <material name="cushion_grey"><color rgba="0.55 0.55 0.58 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.047 0 0.0325" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0286" length="0.016"/></geometry>
      <material name="cushion_grey"><color rgba="0.55 0.55 0.58 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0325" rpy="0 0 0"/>
      <mass value="0.024"/>
      <inertia ixx="9.81552e-06" ixy="0" ixz="2.69163e-22" iyy="5.84358e-05" iyz="0" izz="5.84358e-05"/>
    </inertial>
  </link>
  <joint name="grasp_band_to_sliders" type="fixed">
    <parent link="grasp_band"/>
    <child link="sliders"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_band_to_cups" type="fixed">
    <parent link="grasp_band"/>
    <child link="cups"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_band_to_cushions" type="fixed">
    <parent link="grasp_band"/>
    <child link="cushions"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
