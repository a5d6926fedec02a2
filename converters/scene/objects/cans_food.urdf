<!-- cans: a food tin standing, 7.6 cm across, 11 cm tall, with a paper label around it; 463 g -->
<robot name="cans">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.038" length="0.11"/></geometry>
      <material name="tin"><color rgba="0.75 0.75 0.72 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <mass value="0.46"/>
      <inertia ixx="0.000629893" ixy="0" ixz="0" iyy="0.000629893" iyz="0" izz="0.00033212"/>
    </inertial>
  </link>
  <link name="label">
    <visual>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0385" length="0.08"/></geometry>
      <material name="label_red"><color rgba="0.8 0.15 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="2.71169e-06" ixy="0" ixz="0" iyy="2.71169e-06" iyz="0" izz="2.22338e-06"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_label" type="fixed">
    <parent link="grasp_body"/>
    <child link="label"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
