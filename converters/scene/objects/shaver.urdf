<!-- shaver: an electric foil shaver lying on its back, 12 x 4.5 x 3.2 cm body, head with two foils, a switch; 16 cm long, 202 g -->
<robot name="shaver">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <geometry><box size="0.12 0.045 0.032"/></geometry>
      <material name="body_black"><color rgba="0.12 0.12 0.13 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="3.81e-05" ixy="0" ixz="0" iyy="0.000193" iyz="0" izz="0.000205"/>
    </inertial>
  </link>
  <link name="switch">
    <visual>
      <origin xyz="0 0 0.0015" rpy="0 0 0"/>
      <geometry><box size="0.015 0.01 0.003"/></geometry>
      <material name="switch_blue"><color rgba="0.2 0.45 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0015" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.82e-08" ixy="0" ixz="0" iyy="3.9e-08" iyz="0" izz="5.42e-08"/>
    </inertial>
  </link>
  <link name="head">
    <visual>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.055 0.036"/></geometry>
      <material name="head_silver"><color rgba="0.7 0.7 0.72 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1.44e-05" ixy="0" ixz="0" iyy="7.32e-06" iyz="0" izz="1.31e-05"/>
    </inertial>
  </link>
  <link name="foils">
    <visual>
      <origin xyz="0 0 -0.0085" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.007" length="0.05"/></geometry>
      <material name="foil_metal"><color rgba="0.85 0.85 0.88 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.0085" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.007" length="0.05"/></geometry>
      <material name="foil_metal"><color rgba="0.85 0.85 0.88 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.93e-06" ixy="0" ixz="0" iyy="9.68e-07" iyz="-7.2e-12" izz="2.21e-06"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_switch" type="fixed">
    <parent link="grasp_body"/>
    <child link="switch"/>
    <origin xyz="0.01 0 0.032" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_body_to_head" type="fixed">
    <parent link="grasp_body"/>
    <child link="head"/>
    <origin xyz="0.06 0 0.018" rpy="0 0 0"/>
  </joint>
  <joint name="head_to_foils" type="fixed">
    <parent link="head"/>
    <child link="foils"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/>
  </joint>
</robot>
