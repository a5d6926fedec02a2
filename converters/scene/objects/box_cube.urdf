<!-- box: a 10 cm gift box with a lid overlapping its top 2 cm; 220 g -->
<robot name="box">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.09"/></geometry>
      <material name="box_red"><color rgba="0.75 0.12 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="0.18"/>
      <inertia ixx="0.0002715" ixy="0" ixz="0" iyy="0.0002715" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <link name="lid">
    <visual>
      <origin xyz="0 0 0.089" rpy="0 0 0"/>
      <geometry><box size="0.104 0.104 0.022"/></geometry>
      <material name="lid_gold"><color rgba="0.85 0.7 0.25 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.089" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="3.76667e-05" ixy="0" ixz="0" iyy="3.76667e-05" iyz="0" izz="7.21067e-05"/>
    </inertial>
  </link>
  <joint name="body_to_lid" type="fixed">
    <parent link="body"/>
    <child link="lid"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
