<!-- remote controller: an air-conditioner remote, 14 x 5.5 x 2.2 cm, a display and a keypad on top; 107 g -->
<robot name="remote controller">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <geometry><box size="0.14 0.055 0.022"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.011" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.92417e-05" ixy="0" ixz="0" iyy="0.000167367" iyz="0" izz="0.000188542"/>
    </inertial>
  </link>
  <link name="display">
    <visual>
      <origin xyz="0.038 0 0.0225" rpy="0 0 0"/>
      <geometry><box size="0.045 0.04 0.001"/></geometry>
      <material name="lcd_green"><color rgba="0.55 0.65 0.5 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.038 0 0.0225" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="2.66833e-07" ixy="0" ixz="0" iyy="3.37667e-07" iyz="0" izz="6.04167e-07"/>
    </inertial>
  </link>
  <link name="keypad">
    <visual>
      <origin xyz="-0.028 0 0.023" rpy="0 0 0"/>
      <geometry><box size="0.07 0.04 0.002"/></geometry>
      <material name="keys_grey"><color rgba="0.55 0.55 0.6 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.028 0 0.023" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="6.68333e-07" ixy="0" ixz="0" iyy="2.04333e-06" iyz="0" izz="2.70833e-06"/>
    </inertial>
  </link>
  <joint name="body_to_display" type="fixed">
    <parent link="body"/>
    <child link="display"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_keypad" type="fixed">
    <parent link="body"/>
    <child link="keypad"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
