<!-- shaver: a manual razor lying flat, 11 cm handle, 4 cm head with a blade strip; 13 cm long; 32 g -->
<robot name="shaver">
  <link name="grasp_handle">
    <visual>
      <origin xyz="0 0 0.0045" rpy="0 0 0"/>
      <geometry><box size="0.11 0.012 0.009"/></geometry>
      <material name="razor_blue"><color rgba="0.15 0.35 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0045" rpy="0 0 0"/>
      <mass value="0.025"/>
      <inertia ixx="4.6875e-07" ixy="0" ixz="0" iyy="2.53771e-05" iyz="0" izz="2.55083e-05"/>
    </inertial>
  </link>
  <link name="head">
    <visual>
      <origin xyz="0.062 0 0.0035" rpy="0 0 0"/>
      <geometry><box size="0.016 0.04 0.007"/></geometry>
      <material name="head_grey"><color rgba="0.6 0.6 0.62 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.062 0 0.0035" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="8.245e-07" ixy="0" ixz="0" iyy="1.525e-07" iyz="0" izz="9.28e-07"/>
    </inertial>
  </link>
  <link name="blade">
    <visual>
      <origin xyz="0.062 0 0.00725" rpy="0 0 0"/>
      <geometry><box size="0.006 0.036 0.0005"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.062 0 0.00725" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1.08021e-07" ixy="0" ixz="0" iyy="3.02083e-09" iyz="0" izz="1.11e-07"/>
    </inertial>
  </link>
  <joint name="grasp_handle_to_head" type="fixed">
    <parent link="grasp_handle"/>
    <child link="head"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_handle_to_blade" type="fixed">
    <parent link="grasp_handle"/>
    <child link="blade"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
