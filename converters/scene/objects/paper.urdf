<!-- paper: one A4 sheet lying flat, 29.7 x 21 cm, 0.1 mm thick (80 g/m2); 5 g -->
<robot name="paper">
  <link name="sheet">
    <visual>
      <origin xyz="0 0 5e-05" rpy="0 0 0"/>
      <geometry><box size="0.297 0.21 0.0001"/></geometry>
      <material name="paper_white"><color rgba="0.97 0.97 0.96 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 5e-05" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1.84e-05" ixy="0" ixz="0" iyy="3.68e-05" iyz="0" izz="5.51e-05"/>
    </inertial>
  </link>
</robot>
