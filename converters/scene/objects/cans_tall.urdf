<!-- cans: a 500 ml slim drink can standing, 5.8 cm across, 16.8 cm tall; 524 g -->
<robot name="cans">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.082" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029" length="0.164"/></geometry>
      <material name="can_green"><color rgba="0.1 0.55 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.082" rpy="0 0 0"/>
      <mass value="0.52"/>
      <inertia ixx="0.00127482" ixy="0" ixz="0" iyy="0.00127482" iyz="0" izz="0.00021866"/>
    </inertial>
  </link>
  <link name="lid">
    <visual>
      <origin xyz="0 0 0.166" rpy="0 0 0"/>
      <geometry><cylinder radius="0.026" length="0.004"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.166" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="6.81333e-07" ixy="0" ixz="0" iyy="6.81333e-07" iyz="0" izz="1.352e-06"/>
    </inertial>
  </link>
  <link name="ring_pull">
    <visual>
      <origin xyz="0 0 0.1684" rpy="0 0 0"/>
      <geometry><box size="0.018 0.009 0.0008"/></geometry>
      <material name="dark_grey"><color rgba="0.25 0.25 0.27 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.1684" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="3.40167e-09" ixy="0" ixz="0" iyy="1.35267e-08" iyz="0" izz="1.6875e-08"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_lid" type="fixed">
    <parent link="grasp_body"/>
    <child link="lid"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_body_to_ring_pull" type="fixed">
    <parent link="grasp_body"/>
    <child link="ring_pull"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
