<!-- toothpaste: a 100 ml tube lying flat, 15 x 4.5 x 3 cm, with a crimped end and a screw cap; 18 cm long, 120 g -->
<robot name="toothpaste">
  <link name="grasp_tube">
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.15 0.045 0.03"/></geometry>
      <material name="tube_white"><color rgba="0.93 0.93 0.95 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <mass value="0.11"/>
      <inertia ixx="2.68e-05" ixy="0" ixz="0" iyy="0.000215" iyz="0" izz="0.000225"/>
    </inertial>
  </link>
  <link name="crimp">
    <visual>
      <origin xyz="-0.006 0 0" rpy="0 0 0"/>
      <geometry><box size="0.012 0.05 0.003"/></geometry>
      <material name="tube_red"><color rgba="0.8 0.12 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.006 0 0" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="6.27e-07" ixy="0" ixz="0" iyy="3.83e-08" iyz="0" izz="6.61e-07"/>
    </inertial>
  </link>
  <link name="cap">
    <visual>
      <origin xyz="0.01 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.013" length="0.02"/></geometry>
      <material name="cap_blue"><color rgba="0.15 0.3 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 1.5708 0"/>
      <mass value="0.007"/>
      <inertia ixx="5.29e-07" ixy="0" ixz="0" iyy="5.29e-07" iyz="0" izz="5.91e-07"/>
    </inertial>
  </link>
  <joint name="grasp_tube_to_crimp" type="fixed">
    <parent link="grasp_tube"/>
    <child link="crimp"/>
    <origin xyz="-0.075 0 0.015" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_tube_to_cap" type="fixed">
    <parent link="grasp_tube"/>
    <child link="cap"/>
    <origin xyz="0.075 0 0.015" rpy="0 0 0"/>
  </joint>
</robot>
