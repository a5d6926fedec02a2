<!-- charger: a laptop power brick lying flat, 10 x 5 x 3 cm, a cable stub and an LED at the other end; 315 g -->
<robot name="charger">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.1 0.05 0.03"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="8.5e-05" ixy="0" ixz="0" iyy="0.0002725" iyz="0" izz="0.0003125"/>
    </inertial>
  </link>
  <link name="cable">
    <visual>
      <origin xyz="0.07 0 0.015" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.004" length="0.04"/></geometry>
      <material name="dark_grey"><color rgba="0.25 0.25 0.27 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.07 0 0.015" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.2e-07" ixy="0" ixz="-1.18791e-22" iyy="2.06e-06" iyz="0" izz="2.06e-06"/>
    </inertial>
  </link>
  <link name="led">
    <visual>
      <origin xyz="-0.0502 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.004 0.004"/></geometry>
      <material name="led_green"><color rgba="0.2 0.9 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.0502 0 0.015" rpy="0 0 0"/>
      <mass value="0.0002"/>
      <inertia ixx="5.33333e-10" ixy="0" ixz="0" iyy="2.72667e-10" iyz="0" izz="2.72667e-10"/>
    </inertial>
  </link>
  <joint name="body_to_cable" type="fixed">
    <parent link="body"/>
    <child link="cable"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_led" type="fixed">
    <parent link="body"/>
    <child link="led"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
