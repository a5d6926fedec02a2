<!-- cup: a glass tumbler standing, 7.2 cm across, 10 cm tall, with a thick base; 250 g -->
<robot name="cup">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.054" rpy="0 0 0"/>
      <geometry><cylinder radius="0.036" length="0.092"/></geometry>
      <material name="glass"><color rgba="0.78 0.86 0.88 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.054" rpy="0 0 0"/>
      <mass value="0.17"/>
      <inertia ixx="0.000174987" ixy="0" ixz="0" iyy="0.000174987" iyz="0" izz="0.00011016"/>
    </inertial>
  </link>
  <link name="base">
    <visual>
      <origin xyz="0 0 0.004" rpy="0 0 0"/>
      <geometry><cylinder radius="0.036" length="0.008"/></geometry>
      <material name="glass_base"><color rgba="0.6 0.72 0.76 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.004" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="2.63467e-05" ixy="0" ixz="0" iyy="2.63467e-05" iyz="0" izz="5.184e-05"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_base" type="fixed">
    <parent link="grasp_body"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
