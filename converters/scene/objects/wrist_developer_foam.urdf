<!-- wrist developer: a hand gripper lying flat, a 3 cm coil and two 11 cm foam handles 24 degrees apart; 14 cm long; 180 g -->
<robot name="wrist developer">
  <link name="spring">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.02"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.036"/>
      <inertia ixx="3.225e-06" ixy="0" ixz="0" iyy="3.225e-06" iyz="0" izz="4.05e-06"/>
    </inertial>
  </link>
  <link name="grasp_handle_a">
    <visual>
      <origin xyz="0.0687917 0.0144653 0.011" rpy="0 0 0.21"/>
      <geometry><box size="0.11 0.024 0.022"/></geometry>
      <material name="foam_black"><color rgba="0.12 0.12 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0687917 0.0144653 0.011" rpy="0 0 0"/>
      <mass value="0.072"/>
      <inertia ixx="9.36469e-06" ixy="-1.40971e-05" ixz="0" iyy="7.24993e-05" iyz="0" izz="7.6056e-05"/>
    </inertial>
  </link>
  <link name="grasp_handle_b">
    <visual>
      <origin xyz="0.0687917 -0.0144653 0.011" rpy="0 0 -0.21"/>
      <geometry><box size="0.11 0.024 0.022"/></geometry>
      <material name="foam_black"><color rgba="0.12 0.12 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0687917 -0.0144653 0.011" rpy="0 0 0"/>
      <mass value="0.072"/>
      <inertia ixx="9.36469e-06" ixy="1.40971e-05" ixz="0" iyy="7.24993e-05" iyz="0" izz="7.6056e-05"/>
    </inertial>
  </link>
  <joint name="spring_to_grasp_handle_a" type="fixed">
    <parent link="spring"/>
    <child link="grasp_handle_a"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="spring_to_grasp_handle_b" type="fixed">
    <parent link="spring"/>
    <child link="grasp_handle_b"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
