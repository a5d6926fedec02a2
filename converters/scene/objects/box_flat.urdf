<!-- box: a flat product box, 24 x 17 x 4 cm, a printed strip along one side; 251 g -->
<robot name="box">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.24 0.17 0.04"/></geometry>
      <material name="box_white"><color rgba="0.9 0.9 0.88 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.000635417" ixy="0" ixz="0" iyy="0.00123333" iyz="0" izz="0.00180208"/>
    </inertial>
  </link>
  <link name="strip">
    <visual>
      <origin xyz="0 0.08525 0.02" rpy="0 0 0"/>
      <geometry><box size="0.24 0.0005 0.016"/></geometry>
      <material name="print_blue"><color rgba="0.1 0.3 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0.08525 0.02" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="2.13542e-08" ixy="0" ixz="0" iyy="4.82133e-06" iyz="0" izz="4.80002e-06"/>
    </inertial>
  </link>
  <joint name="body_to_strip" type="fixed">
    <parent link="body"/>
    <child link="strip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
