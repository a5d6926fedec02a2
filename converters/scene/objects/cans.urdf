<!-- cans: a full 330 ml drink can standing, 6.6 cm across, 12 cm tall (body, lid, ring pull); 367 g -->
<robot name="cans">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.057" rpy="0 0 0"/>
      <geometry><cylinder radius="0.033" length="0.114"/></geometry>
      <material name="can_red"><color rgba="0.75 0.05 0.08 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.057" rpy="0 0 0"/>
      <mass value="0.355"/>
      <inertia ixx="0.000481" ixy="0" ixz="0" iyy="0.000481" iyz="0" izz="0.000193"/>
    </inertial>
  </link>
  <link name="lid">
    <visual>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029" length="0.005"/></geometry>
      <material name="aluminium"><color rgba="0.78 0.78 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="2.55e-06" ixy="0" ixz="0" iyy="2.55e-06" iyz="0" izz="5.05e-06"/>
    </inertial>
  </link>
  <link name="ring_pull">
    <visual>
      <origin xyz="0 0 0.0004" rpy="0 0 0"/>
      <geometry><box size="0.02 0.01 0.0008"/></geometry>
      <material name="aluminium_dark"><color rgba="0.6 0.6 0.62 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0004" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="4.19e-09" ixy="0" ixz="0" iyy="1.67e-08" iyz="0" izz="2.08e-08"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_lid" type="fixed">
    <parent link="grasp_body"/>
    <child link="lid"/>
    <origin xyz="0 0 0.114" rpy="0 0 0"/>
  </joint>
  <joint name="lid_to_ring_pull" type="fixed">
    <parent link="lid"/>
    <child link="ring_pull"/>
    <origin xyz="0.01 0 0.005" rpy="0 0 0"/>
  </joint>
</robot>
