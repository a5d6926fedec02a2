<!-- screwdriver: a flat-blade screwdriver lying on its side, 3 cm x 10 cm handle, 6 mm x 10 cm shaft; 21 cm long, 68 g -->
<robot name="screwdriver">
  <link name="grasp_handle">
    <visual>
      <origin xyz="0 0 0.015" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.015" length="0.1"/></geometry>
      <material name="handle_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.015" rpy="0 1.5708 0"/>
      <mass value="0.045"/>
      <inertia ixx="4e-05" ixy="0" ixz="0" iyy="4e-05" iyz="0" izz="5.06e-06"/>
    </inertial>
  </link>
  <link name="shaft">
    <visual>
      <origin xyz="0.05 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.003" length="0.1"/></geometry>
      <material name="steel"><color rgba="0.7 0.7 0.72 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 1.5708 0"/>
      <mass value="0.022"/>
      <inertia ixx="1.84e-05" ixy="0" ixz="0" iyy="1.84e-05" iyz="0" izz="9.9e-08"/>
    </inertial>
  </link>
  <link name="blade">
    <visual>
      <origin xyz="0.004 0 0" rpy="0 0 0"/>
      <geometry><box size="0.008 0.005 0.0012"/></geometry>
      <material name="steel_dark"><color rgba="0.45 0.45 0.48 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.004 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="2.2e-09" ixy="0" ixz="0" iyy="5.45e-09" iyz="0" izz="7.42e-09"/>
    </inertial>
  </link>
  <joint name="grasp_handle_to_shaft" type="fixed">
    <parent link="grasp_handle"/>
    <child link="shaft"/>
    <origin xyz="0.05 0 0.015" rpy="0 0 0"/>
  </joint>
  <joint name="shaft_to_blade" type="fixed">
    <parent link="shaft"/>
    <child link="blade"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
  </joint>
</robot>
