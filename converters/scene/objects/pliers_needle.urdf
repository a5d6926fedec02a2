<!-- pliers: needle-nose pliers lying flat, 7 cm narrow jaws, two 12 cm blue handles 12 degrees apart; 20 cm long; 150 g -->
<robot name="pliers">
  <link name="pivot">
    <visual>
      <origin xyz="0 0 0.0055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.011"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0055" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="4.55e-07" ixy="0" ixz="0" iyy="4.55e-07" iyz="0" izz="6.075e-07"/>
    </inertial>
  </link>
  <link name="jaws">
    <visual>
      <origin xyz="0.039 0 0.0045" rpy="0 0 0"/>
      <geometry><box size="0.07 0.01 0.009"/></geometry>
      <material name="jaw_steel"><color rgba="0.55 0.56 0.6 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.039 0 0.0045" rpy="0 0 0"/>
      <mass value="0.045"/>
      <inertia ixx="6.7875e-07" ixy="0" ixz="0" iyy="1.86788e-05" iyz="0" izz="1.875e-05"/>
    </inertial>
  </link>
  <link name="grasp_handle_a">
    <visual>
      <origin xyz="-0.0656696 0.00628843 0.0045" rpy="0 0 -0.105"/>
      <geometry><box size="0.12 0.012 0.009"/></geometry>
      <material name="grip_blue"><color rgba="0.15 0.3 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.0656696 0.00628843 0.0045" rpy="0 0 0"/>
      <mass value="0.045"/>
      <inertia ixx="1.43098e-06" ixy="5.57213e-06" ixz="0" iyy="5.37165e-05" iyz="0" izz="5.454e-05"/>
    </inertial>
  </link>
  <link name="grasp_handle_b">
    <visual>
      <origin xyz="-0.0656696 -0.00628843 0.0045" rpy="0 0 0.105"/>
      <geometry><box size="0.12 0.012 0.009"/></geometry>
      <material name="grip_blue"><color rgba="0.15 0.3 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.0656696 -0.00628843 0.0045" rpy="0 0 0"/>
      <mass value="0.045"/>
      <inertia ixx="1.43098e-06" ixy="-5.57213e-06" ixz="0" iyy="5.37165e-05" iyz="0" izz="5.454e-05"/>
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
