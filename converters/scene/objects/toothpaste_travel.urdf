<!-- toothpaste: a 20 ml travel tube lying flat, 8 x 2.6 x 1.8 cm, crimped end, screw cap; 10 cm long; 33 g -->
<robot name="toothpaste">
  <link name="grasp_tube">
    <visual>
      <origin xyz="0 0 0.009" rpy="0 0 0"/>
      <geometry><box size="0.08 0.026 0.018"/></geometry>
      <material name="tube_blue"><color rgba="0.2 0.4 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.009" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="2.5e-06" ixy="0" ixz="0" iyy="1.681e-05" iyz="0" izz="1.769e-05"/>
    </inertial>
  </link>
  <link name="crimp">
    <visual>
      <origin xyz="-0.044 0 0.00905" rpy="0 0 0"/>
      <geometry><box size="0.008 0.03 0.0025"/></geometry>
      <material name="crimp_silver"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.044 0 0.00905" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="7.55208e-08" ixy="0" ixz="0" iyy="5.85417e-09" iyz="0" izz="8.03333e-08"/>
    </inertial>
  </link>
  <link name="cap">
    <visual>
      <origin xyz="0.046 0 0.009" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.008" length="0.012"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.046 0 0.009" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="6.4e-08" ixy="0" ixz="4.89859e-25" iyy="5.6e-08" iyz="0" izz="5.6e-08"/>
    </inertial>
  </link>
  <joint name="grasp_tube_to_crimp" type="fixed">
    <parent link="grasp_tube"/>
    <child link="crimp"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_tube_to_cap" type="fixed">
    <parent link="grasp_tube"/>
    <child link="cap"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
