<!-- towel: a folded hand towel, 25 x 15 x 3.5 cm, with the rounded fold at one end; 27 x 15 x 3.5 cm, 200 g -->
<robot name="towel">
  <link name="layers">
    <visual>
      <origin xyz="0 0 0.0175" rpy="0 0 0"/>
      <geometry><box size="0.25 0.15 0.035"/></geometry>
      <material name="terry_blue"><color rgba="0.55 0.75 0.85 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0175" rpy="0 0 0"/>
      <mass value="0.18"/>
      <inertia ixx="0.000356" ixy="0" ixz="0" iyy="0.000956" iyz="0" izz="0.00127"/>
    </inertial>
  </link>
  <link name="fold">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0175" length="0.15"/></geometry>
      <material name="terry_blue_fold"><color rgba="0.5 0.7 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="3.9e-05" ixy="0" ixz="0" iyy="3.9e-05" iyz="0" izz="3.06e-06"/>
    </inertial>
  </link>
  <joint name="layers_to_fold" type="fixed">
    <parent link="layers"/>
    <child link="fold"/>
    <origin xyz="0.125 0 0.0175" rpy="0 0 0"/>
  </joint>
</robot>
