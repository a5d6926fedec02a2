<!-- headset: gaming headphones standing on their 10 cm ear cups, a padded band, a boom microphone; 340 g -->
<robot name="headset">
  <link name="grasp_band">
    <visual>
      <origin xyz="0 0 0.204" rpy="0 0 0"/>
      <geometry><box size="0.168 0.028 0.008"/></geometry>
      <material name="band_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.204" rpy="0 0 0"/>
      <mass value="0.066"/>
      <inertia ixx="4.664e-06" ixy="0" ixz="0" iyy="0.000155584" iyz="0" izz="0.000159544"/>
    </inertial>
  </link>
  <link name="sliders">
    <visual>
      <origin xyz="-0.077 0 0.125" rpy="0 0 0"/>
      <geometry><box size="0.006 0.024 0.15"/></geometry>
      <material name="slider_steel"><color rgba="0.65 0.65 0.68 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.077 0 0.125" rpy="0 0 0"/>
      <geometry><box size="0.006 0.024 0.15"/></geometry>
      <material name="slider_steel"><color rgba="0.65 0.65 0.68 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="0.033"/>
      <inertia ixx="6.3459e-05" ixy="0" ixz="0" iyy="0.000257631" iyz="0" izz="0.00019734"/>
    </inertial>
  </link>
  <link name="cups">
    <visual>
      <origin xyz="-0.0625 0 0.05" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.05" length="0.035"/></geometry>
      <material name="cups_red"><color rgba="0.7 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0625 0 0.05" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.05" length="0.035"/></geometry>
      <material name="cups_red"><color rgba="0.7 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.1815"/>
      <inertia ixx="0.000226875" ixy="0" ixz="5.81152e-21" iyy="0.00084095" iyz="0" izz="0.00084095"/>
    </inertial>
  </link>
  <link name="cushions">
    <visual>
      <origin xyz="-0.037 0 0.05" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.044" length="0.016"/></geometry>
      <material name="cushion_black"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.037 0 0.05" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.044" length="0.016"/></geometry>
      <material name="cushion_black"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.0495"/>
      <inertia ixx="4.7916e-05" ixy="0" ixz="1.40234e-21" iyy="9.27795e-05" iyz="0" izz="9.27795e-05"/>
    </inertial>
  </link>
  <link name="mic">
    <visual>
      <origin xyz="-0.082 -0.045 0.035" rpy="1.5708 0 0.3"/>
      <geometry><cylinder radius="0.0035" length="0.1"/></geometry>
      <material name="mic_grey"><color rgba="0.4 0.4 0.42 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.082 -0.045 0.035" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="7.63886e-06" ixy="2.34403e-06" ixz="-1.50241e-22" iyy="7.86344e-07" iyz="4.85688e-22" izz="8.36396e-06"/>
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
  <joint name="grasp_band_to_mic" type="fixed">
    <parent link="grasp_band"/>
    <child link="mic"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
