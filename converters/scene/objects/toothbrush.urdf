<!-- toothbrush: a toothbrush lying flat, 12 cm handle, clear neck, head with white bristles; 19 cm long, 18 g -->
<robot name="toothbrush">
  <link name="grasp_handle">
    <visual>
      <origin xyz="0 0 0.006" rpy="0 0 0"/>
      <geometry><box size="0.12 0.014 0.012"/></geometry>
      <material name="plastic_blue"><color rgba="0.15 0.4 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.006" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="3.4e-07" ixy="0" ixz="0" iyy="1.45e-05" iyz="0" izz="1.46e-05"/>
    </inertial>
  </link>
  <link name="neck">
    <visual>
      <origin xyz="0.0225 0 0" rpy="0 0 0"/>
      <geometry><box size="0.045 0.008 0.006"/></geometry>
      <material name="plastic_clear"><color rgba="0.8 0.86 0.9 0.6"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0225 0 0" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="2.5e-08" ixy="0" ixz="0" iyy="5.15e-07" iyz="0" izz="5.22e-07"/>
    </inertial>
  </link>
  <link name="head">
    <visual>
      <origin xyz="0.0135 0 0" rpy="0 0 0"/>
      <geometry><box size="0.027 0.012 0.005"/></geometry>
      <material name="head_blue"><color rgba="0.12 0.32 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0135 0 0" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="2.82e-08" ixy="0" ixz="0" iyy="1.26e-07" iyz="0" izz="1.45e-07"/>
    </inertial>
  </link>
  <link name="bristles">
    <visual>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.024 0.01 0.01"/></geometry>
      <material name="bristle_white"><color rgba="0.96 0.96 0.96 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1.67e-08" ixy="0" ixz="0" iyy="5.63e-08" iyz="0" izz="5.63e-08"/>
    </inertial>
  </link>
  <joint name="grasp_handle_to_neck" type="fixed">
    <parent link="grasp_handle"/>
    <child link="neck"/>
    <origin xyz="0.06 0 0.005" rpy="0 0 0"/>
  </joint>
  <joint name="neck_to_head" type="fixed">
    <parent link="neck"/>
    <child link="head"/>
    <origin xyz="0.045 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="head_to_bristles" type="fixed">
    <parent link="head"/>
    <child link="bristles"/>
    <origin xyz="0.0135 0 0.0025" rpy="0 0 0"/>
  </joint>
</robot>
