<!-- cup: a ceramic mug standing, 8 cm across, 8 cm tall, with a C-shaped handle; 11 cm wide with it, 290 g -->
<robot name="cup">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
      <material name="ceramic_white"><color rgba="0.95 0.95 0.92 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.26"/>
      <inertia ixx="0.000243" ixy="0" ixz="0" iyy="0.000243" iyz="0" izz="0.000208"/>
    </inertial>
  </link>
  <link name="handle">
    <visual>
      <origin xyz="0.011 0 0.022" rpy="0 0 0"/>
      <geometry><box size="0.022 0.012 0.008"/></geometry>
      <material name="ceramic_red"><color rgba="0.75 0.15 0.12 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.011 0 -0.022" rpy="0 0 0"/>
      <geometry><box size="0.022 0.012 0.008"/></geometry>
      <material name="ceramic_red"><color rgba="0.75 0.15 0.12 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.026 0 0" rpy="0 0 0"/>
      <geometry><box size="0.008 0.012 0.052"/></geometry>
      <material name="ceramic_red"><color rgba="0.75 0.15 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.019125 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.07e-05" ixy="0" ixz="0" iyy="1.27e-05" iyz="0" izz="2.68e-06"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_handle" type="fixed">
    <parent link="grasp_body"/>
    <child link="handle"/>
    <origin xyz="0.04 0 0.04" rpy="0 0 0"/>
  </joint>
</robot>
