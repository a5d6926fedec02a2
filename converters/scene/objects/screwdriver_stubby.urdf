<!-- screwdriver: a stubby screwdriver lying on its side, 3.6 x 6 cm handle, 3.5 cm shaft; 10.3 cm long; 59 g -->
<robot name="screwdriver">
  <link name="grasp_handle">
    <visual>
      <origin xyz="0 0 0.018" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.018" length="0.06"/></geometry>
      <material name="handle_orange"><color rgba="0.9 0.45 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.018" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="8.1e-06" ixy="0" ixz="-6.70494e-22" iyy="1.905e-05" iyz="0" izz="1.905e-05"/>
    </inertial>
  </link>
  <link name="shaft">
    <visual>
      <origin xyz="0.0475 0 0.018" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.003" length="0.035"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0475 0 0.018" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.6e-08" ixy="0" ixz="-4.89042e-23" iyy="8.34667e-07" iyz="0" izz="8.34667e-07"/>
    </inertial>
  </link>
  <link name="tip">
    <visual>
      <origin xyz="0.069 0 0.018" rpy="0 0 0"/>
      <geometry><box size="0.008 0.005 0.0012"/></geometry>
      <material name="dark_grey"><color rgba="0.25 0.25 0.27 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.069 0 0.018" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="2.20333e-09" ixy="0" ixz="0" iyy="5.45333e-09" iyz="0" izz="7.41667e-09"/>
    </inertial>
  </link>
  <joint name="grasp_handle_to_shaft" type="fixed">
    <parent link="grasp_handle"/>
    <child link="shaft"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_handle_to_tip" type="fixed">
    <parent link="grasp_handle"/>
    <child link="tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
