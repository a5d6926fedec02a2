<!-- wallet: a slim card holder lying flat, 10 x 7 x 0.6 cm, a card sticking out of it; 35 g -->
<robot name="wallet">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.003" rpy="0 0 0"/>
      <geometry><box size="0.1 0.07 0.006"/></geometry>
      <material name="leather_black"><color rgba="0.1 0.09 0.09 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.003" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.234e-05" ixy="0" ixz="0" iyy="2.509e-05" iyz="0" izz="3.725e-05"/>
    </inertial>
  </link>
  <link name="card">
    <visual>
      <origin xyz="0.015 0 0.003" rpy="0 0 0"/>
      <geometry><box size="0.0856 0.054 0.0008"/></geometry>
      <material name="card_blue"><color rgba="0.2 0.4 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.015 0 0.003" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1.21527e-06" ixy="0" ixz="0" iyy="3.05333e-06" iyz="0" izz="4.26807e-06"/>
    </inertial>
  </link>
  <joint name="body_to_card" type="fixed">
    <parent link="body"/>
    <child link="card"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
