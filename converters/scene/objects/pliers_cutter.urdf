<!-- pliers: diagonal cutters lying flat, 2.5 cm jaws, two 11 cm red handles 20 degrees apart; 14 cm long; 140 g -->
<robot name="pliers">
  <link name="pivot">
    <visual>
      <origin xyz="0 0 0.006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.012"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.006" rpy="0 0 0"/>
      <mass value="0.014"/>
      <inertia ixx="4.515e-07" ixy="0" ixz="0" iyy="4.515e-07" iyz="0" izz="5.67e-07"/>
    </inertial>
  </link>
  <link name="jaws">
    <visual>
      <origin xyz="0.0165 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.025 0.02 0.01"/></geometry>
      <material name="jaw_steel"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0165 0 0.005" rpy="0 0 0"/>
      <mass value="0.042"/>
      <inertia ixx="1.75e-06" ixy="0" ixz="0" iyy="2.5375e-06" iyz="0" izz="3.5875e-06"/>
    </inertial>
  </link>
  <link name="grasp_handle_a">
    <visual>
      <origin xyz="-0.06016 0.00957595 0.005" rpy="0 0 -0.175"/>
      <geometry><box size="0.11 0.015 0.01"/></geometry>
      <material name="grip_red"><color rgba="0.75 0.12 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.06016 0.00957595 0.005" rpy="0 0 0"/>
      <mass value="0.042"/>
      <inertia ixx="2.39741e-06" ixy="7.12585e-06" ixz="0" iyy="4.14401e-05" iyz="0" izz="4.31375e-05"/>
    </inertial>
  </link>
  <link name="grasp_handle_b">
    <visual>
      <origin xyz="-0.06016 -0.00957595 0.005" rpy="0 0 0.175"/>
      <geometry><box size="0.11 0.015 0.01"/></geometry>
      <material name="grip_red"><color rgba="0.75 0.12 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.06016 -0.00957595 0.005" rpy="0 0 0"/>
      <mass value="0.042"/>
      <inertia ixx="2.39741e-06" ixy="-7.12585e-06" ixz="0" iyy="4.14401e-05" iyz="0" izz="4.31375e-05"/>
    </inertial>
  </link>
  <joint name="pivot_to_jaws" type="fixed">
    <parent link="pivot"/>
    <child link="jaws"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="pivot_to_grasp_handle_a" type="fixed">
    <parent link="pivot"/>
    <child link="grasp_handle_a"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="pivot_to_grasp_handle_b" type="fixed">
    <parent link="pivot"/>
    <child link="grasp_handle_b"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
