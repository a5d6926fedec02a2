<!-- wrist developer: a spring hand grip lying flat, a 2.4 cm coil and two 2.8 cm x 10 cm handles 30 degrees apart; 12 cm long, 150 g -->
<robot name="wrist developer">
  <link name="spring">
    <visual>
      <origin xyz="0 0 0.014" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.02"/></geometry>
      <material name="spring_steel"><color rgba="0.6 0.6 0.62 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.014" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="2.08e-06" ixy="0" ixz="0" iyy="2.08e-06" iyz="0" izz="2.16e-06"/>
    </inertial>
  </link>
  <link name="grasp_handle_a">
    <visual>
      <origin xyz="0.062 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.014" length="0.1"/></geometry>
      <material name="foam_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.062 0 0" rpy="0 1.5708 0"/>
      <mass value="0.06"/>
      <inertia ixx="5.29e-05" ixy="0" ixz="0" iyy="5.29e-05" iyz="0" izz="5.88e-06"/>
    </inertial>
  </link>
  <link name="grasp_handle_b">
    <visual>
      <origin xyz="0.062 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.014" length="0.1"/></geometry>
      <material name="foam_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.062 0 0" rpy="0 1.5708 0"/>
      <mass value="0.06"/>
      <inertia ixx="5.29e-05" ixy="0" ixz="0" iyy="5.29e-05" iyz="0" izz="5.88e-06"/>
    </inertial>
  </link>
  <joint name="spring_to_grasp_handle_a" type="fixed">
    <parent link="spring"/>
    <child link="grasp_handle_a"/>
    <origin xyz="0 0 0.014" rpy="0 0 0.26"/>
  </joint>
  <joint name="spring_to_grasp_handle_b" type="fixed">
    <parent link="spring"/>
    <child link="grasp_handle_b"/>
    <origin xyz="0 0 0.014" rpy="0 0 -0.26"/>
  </joint>
</robot>
