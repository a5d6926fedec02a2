<!-- stapler: a desk stapler, 16 x 4 cm base, arm above it, hinge at the back; 3.3 cm tall, 250 g -->
<robot name="stapler">
  <link name="base">
    <visual>
      <origin xyz="0 0 0.004" rpy="0 0 0"/>
      <geometry><box size="0.16 0.04 0.008"/></geometry>
      <material name="base_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.004" rpy="0 0 0"/>
      <mass value="0.11"/>
      <inertia ixx="1.53e-05" ixy="0" ixz="0" iyy="0.000235" iyz="0" izz="0.000249"/>
    </inertial>
  </link>
  <link name="arm">
    <visual>
      <origin xyz="0.005 0 0.014" rpy="0 0 0"/>
      <geometry><box size="0.15 0.036 0.022"/></geometry>
      <material name="arm_grey"><color rgba="0.35 0.35 0.38 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.005 0 0.014" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="1.78e-05" ixy="0" ixz="0" iyy="0.00023" iyz="0" izz="0.000238"/>
    </inertial>
  </link>
  <link name="hinge">
    <visual>
      <origin xyz="0 0 0.008" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.008" length="0.03"/></geometry>
      <material name="hinge_dark"><color rgba="0.2 0.2 0.2 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.008" rpy="1.5708 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="1.82e-06" ixy="0" ixz="0" iyy="1.82e-06" iyz="0" izz="6.4e-07"/>
    </inertial>
  </link>
  <joint name="base_to_arm" type="fixed">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.008" rpy="0 0 0"/>
  </joint>
  <joint name="base_to_hinge" type="fixed">
    <parent link="base"/>
    <child link="hinge"/>
    <origin xyz="-0.07 0 0.008" rpy="0 0 0"/>
  </joint>
</robot>
