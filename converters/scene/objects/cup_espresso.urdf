<!-- cup: a small espresso cup standing, 6 cm across, 6 cm tall, with a handle; 100 g -->
<robot name="cup">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.06"/></geometry>
      <material name="porcelain"><color rgba="0.93 0.9 0.85 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="4.725e-05" ixy="0" ixz="0" iyy="4.725e-05" iyz="0" izz="4.05e-05"/>
    </inertial>
  </link>
  <link name="handle">
    <visual>
      <origin xyz="0.038 0 0.042" rpy="0 0 0"/>
      <geometry><box size="0.016 0.008 0.006"/></geometry>
      <material name="porcelain_blue"><color rgba="0.2 0.3 0.6 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.038 0 0.016" rpy="0 0 0"/>
      <geometry><box size="0.016 0.008 0.006"/></geometry>
      <material name="porcelain_blue"><color rgba="0.2 0.3 0.6 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.043 0 0.029" rpy="0 0 0"/>
      <geometry><box size="0.006 0.008 0.032"/></geometry>
      <material name="porcelain_blue"><color rgba="0.2 0.3 0.6 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0405 0 0.029" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.34e-06" ixy="0" ixz="-3.97047e-23" iyy="1.47083e-06" iyz="0" izz="2.375e-07"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_handle" type="fixed">
    <parent link="grasp_body"/>
    <child link="handle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
