<!-- wallet: a long zip wallet lying flat, 19 x 9.5 x 2 cm, a zip along its side; 164 g -->
<robot name="wallet">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.19 0.095 0.02"/></geometry>
      <material name="leather_brown"><color rgba="0.45 0.25 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.16"/>
      <inertia ixx="0.000125667" ixy="0" ixz="0" iyy="0.000486667" iyz="0" izz="0.000601667"/>
    </inertial>
  </link>
  <link name="zip">
    <visual>
      <origin xyz="0 0.04775 0.01" rpy="0 0 0"/>
      <geometry><box size="0.19 0.0005 0.004"/></geometry>
      <material name="zip_gold"><color rgba="0.8 0.65 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0.04775 0.01" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="5.41667e-09" ixy="0" ixz="0" iyy="1.20387e-05" iyz="0" izz="1.20334e-05"/>
    </inertial>
  </link>
  <joint name="body_to_zip" type="fixed">
    <parent link="body"/>
    <child link="zip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
