<!-- charger: a phone wall charger lying on its side, 4 x 4.5 x 2.8 cm body, two 19 mm pins, a USB port; 50 g -->
<robot name="charger">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.014" rpy="0 0 0"/>
      <geometry><box size="0.04 0.045 0.028"/></geometry>
      <material name="plastic_white"><color rgba="0.95 0.95 0.95 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.014" rpy="0 0 0"/>
      <mass value="0.045"/>
      <inertia ixx="1.05e-05" ixy="0" ixz="0" iyy="8.94e-06" iyz="0" izz="1.36e-05"/>
    </inertial>
  </link>
  <link name="pins">
    <visual>
      <origin xyz="0.0095 -0.0095 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0024" length="0.019"/></geometry>
      <material name="nickel"><color rgba="0.75 0.72 0.6 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0095 0.0095 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0024" length="0.019"/></geometry>
      <material name="nickel"><color rgba="0.75 0.72 0.6 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0095 0 0" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="3.73e-07" ixy="0" ixz="4.21e-13" iyy="1.26e-07" iyz="0" izz="4.87e-07"/>
    </inertial>
  </link>
  <link name="usb_port">
    <visual>
      <origin xyz="-0.0005 0 0" rpy="0 0 0"/>
      <geometry><box size="0.001 0.012 0.0045"/></geometry>
      <material name="port_black"><color rgba="0.05 0.05 0.05 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.0005 0 0" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="6.84e-09" ixy="0" ixz="0" iyy="8.85e-10" iyz="0" izz="6.04e-09"/>
    </inertial>
  </link>
  <joint name="body_to_pins" type="fixed">
    <parent link="body"/>
    <child link="pins"/>
    <origin xyz="0.02 0 0.014" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_usb_port" type="fixed">
    <parent link="body"/>
    <child link="usb_port"/>
    <origin xyz="-0.02 0 0.014" rpy="0 0 0"/>
  </joint>
</robot>
