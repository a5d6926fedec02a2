<!-- wrench: an adjustable wrench lying flat, 15 cm handle, a 4 x 4.5 cm head with a worm screw; 19 cm long; 235 g -->
<robot name="wrench">
  <link name="grasp_shaft">
    <visual>
      <origin xyz="0 0 0.0045" rpy="0 0 0"/>
      <geometry><box size="0.15 0.02 0.009"/></geometry>
      <material name="handle_steel"><color rgba="0.6 0.6 0.63 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0045" rpy="0 0 0"/>
      <mass value="0.14"/>
      <inertia ixx="5.61167e-06" ixy="0" ixz="0" iyy="0.000263445" iyz="0" izz="0.000267167"/>
    </inertial>
  </link>
  <link name="head">
    <visual>
      <origin xyz="0.095 0 0.0055" rpy="0 0 0"/>
      <geometry><box size="0.04 0.045 0.011"/></geometry>
      <material name="head_steel"><color rgba="0.72 0.72 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.095 0 0.0055" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="1.6095e-05" ixy="0" ixz="0" iyy="1.29075e-05" iyz="0" izz="2.71875e-05"/>
    </inertial>
  </link>
  <link name="worm">
    <visual>
      <origin xyz="0.08 -0.012 0.005" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0045" length="0.016"/></geometry>
      <material name="worm_dark"><color rgba="0.35 0.35 0.38 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.08 -0.012 0.005" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="5.0625e-08" ixy="0" ixz="-4.98151e-24" iyy="1.31979e-07" iyz="0" izz="1.31979e-07"/>
    </inertial>
  </link>
  <joint name="grasp_shaft_to_head" type="fixed">
    <parent link="grasp_shaft"/>
    <child link="head"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_shaft_to_worm" type="fixed">
    <parent link="grasp_shaft"/>
    <child link="worm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
