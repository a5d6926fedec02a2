<!-- pliers: combination pliers lying flat, 5 cm jaws, pivot, two 12.5 cm handles 11 degrees apart; 18.5 cm long, 190 g -->
<robot name="pliers">
  <link name="pivot">
    <visual>
      <origin xyz="0 0 0.006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.012"/></geometry>
      <material name="steel_dark"><color rgba="0.4 0.4 0.42 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.006" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="9.67e-07" ixy="0" ixz="0" iyy="9.67e-07" iyz="0" izz="1.21e-06"/>
    </inertial>
  </link>
  <link name="jaws">
    <visual>
      <origin xyz="0.027 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.018 0.01"/></geometry>
      <material name="steel"><color rgba="0.55 0.55 0.58 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.027 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="2.12e-06" ixy="0" ixz="0" iyy="1.3e-05" iyz="0" izz="1.41e-05"/>
    </inertial>
  </link>
  <link name="grasp_handle_a">
    <visual>
      <origin xyz="-0.07 0 0" rpy="0 0 0"/>
      <geometry><box size="0.125 0.014 0.01"/></geometry>
      <material name="grip_red"><color rgba="0.75 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.07 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.23e-06" ixy="0" ixz="0" iyy="6.55e-05" iyz="0" izz="6.59e-05"/>
    </inertial>
  </link>
  <link name="grasp_handle_b">
    <visual>
      <origin xyz="-0.07 0 0" rpy="0 0 0"/>
      <geometry><box size="0.125 0.014 0.01"/></geometry>
      <material name="grip_red"><color rgba="0.75 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.07 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.23e-06" ixy="0" ixz="0" iyy="6.55e-05" iyz="0" izz="6.59e-05"/>
    </inertial>
  </link>
  <joint name="pivot_to_jaws" type="fixed">
    <parent link="pivot"/>
    <child link="jaws"/>
    <origin xyz="0 0 0.006" rpy="0 0 0"/>
  </joint>
  <joint name="pivot_to_grasp_handle_a" type="fixed">
    <parent link="pivot"/>
    <child link="grasp_handle_a"/>
    <origin xyz="0 0 0.006" rpy="0 0 0.095"/>
  </joint>
  <joint name="pivot_to_grasp_handle_b" type="fixed">
    <parent link="pivot"/>
    <child link="grasp_handle_b"/>
    <origin xyz="0 0 0.006" rpy="0 0 -0.095"/>
  </joint>
</robot>
