<!-- screwdriver: a precision screwdriver lying on its side, 1.4 x 9 cm handle with a swivel cap, 5 cm shaft; 14.8 cm long; 15 g -->
<robot name="screwdriver">
  <link name="grasp_handle">
    <visual>
      <origin xyz="0 0 0.0075" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.007" length="0.09"/></geometry>
      <material name="handle_black"><color rgba="0.12 0.12 0.14 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="2.94e-07" ixy="0" ixz="-4.86981e-22" iyy="8.247e-06" iyz="0" izz="8.247e-06"/>
    </inertial>
  </link>
  <link name="cap">
    <visual>
      <origin xyz="-0.049 0 0.0075" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0075" length="0.008"/></geometry>
      <material name="cap_blue"><color rgba="0.2 0.4 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.049 0 0.0075" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="2.8125e-08" ixy="0" ixz="5.34507e-25" iyy="1.93958e-08" iyz="0" izz="1.93958e-08"/>
    </inertial>
  </link>
  <link name="shaft">
    <visual>
      <origin xyz="0.07 0 0.0075" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0015" length="0.05"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.07 0 0.0075" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="2.25e-09" ixy="0" ixz="-2.54446e-23" iyy="4.17792e-07" iyz="0" izz="4.17792e-07"/>
    </inertial>
  </link>
  <joint name="grasp_handle_to_cap" type="fixed">
    <parent link="grasp_handle"/>
    <child link="cap"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_handle_to_shaft" type="fixed">
    <parent link="grasp_handle"/>
    <child link="shaft"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
