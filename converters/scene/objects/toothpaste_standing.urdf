<!-- toothpaste: a tube standing on its 4 cm flip-top cap, 4.8 x 2.8 x 13 cm tube, crimped at the top; 15.8 cm tall; 120 g -->
<robot name="toothpaste">
  <link name="cap">
    <visual>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.022"/></geometry>
      <material name="cap_white"><color rgba="0.95 0.95 0.95 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="1.12267e-06" ixy="0" ixz="0" iyy="1.12267e-06" iyz="0" izz="1.6e-06"/>
    </inertial>
  </link>
  <link name="grasp_tube">
    <visual>
      <origin xyz="0 0 0.087" rpy="0 0 0"/>
      <geometry><box size="0.048 0.028 0.13"/></geometry>
      <material name="tube_red"><color rgba="0.8 0.12 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.087" rpy="0 0 0"/>
      <mass value="0.11"/>
      <inertia ixx="0.000162103" ixy="0" ixz="0" iyy="0.000176037" iyz="0" izz="2.83067e-05"/>
    </inertial>
  </link>
  <link name="crimp">
    <visual>
      <origin xyz="0 0 0.155" rpy="0 0 0"/>
      <geometry><box size="0.052 0.003 0.006"/></geometry>
      <material name="crimp_white"><color rgba="0.9 0.9 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.155" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="7.5e-09" ixy="0" ixz="0" iyy="4.56667e-07" iyz="0" izz="4.52167e-07"/>
    </inertial>
  </link>
  <joint name="cap_to_grasp_tube" type="fixed">
    <parent link="cap"/>
    <child link="grasp_tube"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="cap_to_crimp" type="fixed">
    <parent link="cap"/>
    <child link="crimp"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
