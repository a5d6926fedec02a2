<!-- paper: an A4 sheet folded in half lying flat, 21 x 14.85 cm, printed inside; 5 g -->
<robot name="paper">
  <link name="sheet">
    <visual>
      <origin xyz="0 0 5e-05" rpy="0 0 0"/>
      <geometry><box size="0.21 0.1485 0.0001"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 5e-05" rpy="0 0 0"/>
      <mass value="0.0025"/>
      <inertia ixx="4.59422e-06" ixy="0" ixz="0" iyy="9.1875e-06" iyz="0" izz="1.37817e-05"/>
    </inertial>
  </link>
  <link name="top_half">
    <visual>
      <origin xyz="-0.001 0 0.00015" rpy="0 0 0"/>
      <geometry><box size="0.208 0.1485 0.0001"/></geometry>
      <material name="print_grey"><color rgba="0.82 0.82 0.85 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.001 0 0.00015" rpy="0 0 0"/>
      <mass value="0.0025"/>
      <inertia ixx="4.59422e-06" ixy="0" ixz="0" iyy="9.01334e-06" iyz="0" izz="1.36076e-05"/>
    </inertial>
  </link>
  <joint name="sheet_to_top_half" type="fixed">
    <parent link="sheet"/>
    <child link="top_half"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
