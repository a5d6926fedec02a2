<!-- toothbrush: a child's toothbrush lying flat, chunky 10 cm handle, short neck, small head; 15 cm long; 15 g -->
<robot name="toothbrush">
  <link name="grasp_handle">
    <visual>
      <origin xyz="0 0 0.007" rpy="0 0 0"/>
      <geometry><box size="0.1 0.018 0.014"/></geometry>
      <material name="handle_green"><color rgba="0.3 0.75 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.007" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="5.2e-07" ixy="0" ixz="0" iyy="1.0196e-05" iyz="0" izz="1.0324e-05"/>
    </inertial>
  </link>
  <link name="neck">
    <visual>
      <origin xyz="0.0675 0 0.003" rpy="0 0 0"/>
      <geometry><box size="0.035 0.008 0.006"/></geometry>
      <material name="neck_purple"><color rgba="0.6 0.3 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0675 0 0.003" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.66667e-08" ixy="0" ixz="0" iyy="2.10167e-07" iyz="0" izz="2.14833e-07"/>
    </inertial>
  </link>
  <link name="bristles">
    <visual>
      <origin xyz="0.076 0 0.0105" rpy="0 0 0"/>
      <geometry><box size="0.018 0.01 0.009"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.076 0 0.0105" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1.50833e-08" ixy="0" ixz="0" iyy="3.375e-08" iyz="0" izz="3.53333e-08"/>
    </inertial>
  </link>
  <joint name="grasp_handle_to_neck" type="fixed">
    <parent link="grasp_handle"/>
    <child link="neck"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_handle_to_bristles" type="fixed">
    <parent link="grasp_handle"/>
    <child link="bristles"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
