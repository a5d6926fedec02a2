<!-- mobile phone: a smartphone in a thick case lying screen up, 15.2 x 7.6 x 1.1 cm; 220 g -->
<robot name="mobile phone">
  <link name="case">
    <visual>
      <origin xyz="0 0 0.0055" rpy="0 0 0"/>
      <geometry><box size="0.152 0.076 0.011"/></geometry>
      <material name="case_red"><color rgba="0.7 0.1 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0055" rpy="0 0 0"/>
      <mass value="0.21"/>
      <inertia ixx="0.000103197" ixy="0" ixz="0" iyy="0.000406437" iyz="0" izz="0.0005054"/>
    </inertial>
  </link>
  <link name="screen">
    <visual>
      <origin xyz="0 0 0.01125" rpy="0 0 0"/>
      <geometry><box size="0.14 0.066 0.0005"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.01125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="3.63021e-06" ixy="0" ixz="0" iyy="1.63335e-05" iyz="0" izz="1.99633e-05"/>
    </inertial>
  </link>
  <joint name="case_to_screen" type="fixed">
    <parent link="case"/>
    <child link="screen"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
