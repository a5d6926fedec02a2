<!-- box: a cracker box standing, 14 x 6 x 20 cm, a printed panel on its front; 302 g -->
<robot name="box">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.14 0.06 0.2"/></geometry>
      <material name="carton_yellow"><color rgba="0.95 0.75 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00109" ixy="0" ixz="0" iyy="0.00149" iyz="0" izz="0.00058"/>
    </inertial>
  </link>
  <link name="panel">
    <visual>
      <origin xyz="0 -0.03025 0.105" rpy="0 0 0"/>
      <geometry><box size="0.1 0.0005 0.09"/></geometry>
      <material name="print_red"><color rgba="0.8 0.15 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 -0.03025 0.105" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.35004e-06" ixy="0" ixz="0" iyy="3.01667e-06" iyz="0" izz="1.66671e-06"/>
    </inertial>
  </link>
  <joint name="body_to_panel" type="fixed">
    <parent link="body"/>
    <child link="panel"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
