<!-- remote controller: a TV remote, 18 x 5 x 2 cm, keypad, direction pad and power button on top; 118 g -->
<robot name="remote controller">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.18 0.05 0.02"/></geometry>
      <material name="body_dark_grey"><color rgba="0.18 0.18 0.2 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.11"/>
      <inertia ixx="2.66e-05" ixy="0" ixz="0" iyy="0.000301" iyz="0" izz="0.00032"/>
    </inertial>
  </link>
  <link name="keypad">
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><box size="0.09 0.036 0.002"/></geometry>
      <material name="keys_grey"><color rgba="0.55 0.55 0.58 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="5.42e-07" ixy="0" ixz="0" iyy="3.38e-06" iyz="0" izz="3.91e-06"/>
    </inertial>
  </link>
  <link name="dpad">
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.011" length="0.002"/></geometry>
      <material name="dpad_silver"><color rgba="0.72 0.72 0.74 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="6.12e-08" ixy="0" ixz="0" iyy="6.12e-08" iyz="0" izz="1.21e-07"/>
    </inertial>
  </link>
  <link name="power_button">
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.002"/></geometry>
      <material name="power_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="2.17e-09" ixy="0" ixz="0" iyy="2.17e-09" iyz="0" izz="4e-09"/>
    </inertial>
  </link>
  <joint name="body_to_keypad" type="fixed">
    <parent link="body"/>
    <child link="keypad"/>
    <origin xyz="-0.03 0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_dpad" type="fixed">
    <parent link="body"/>
    <child link="dpad"/>
    <origin xyz="0.04 0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_power_button" type="fixed">
    <parent link="body"/>
    <child link="power_button"/>
    <origin xyz="0.075 0.013 0.02" rpy="0 0 0"/>
  </joint>
</robot>
