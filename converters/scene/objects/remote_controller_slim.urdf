<!-- remote controller: a slim remote, 15 x 4 x 1.5 cm, round buttons and a direction pad; 84 g -->
<robot name="remote controller">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <geometry><box size="0.15 0.04 0.015"/></geometry>
      <material name="remote_silver"><color rgba="0.7 0.7 0.72 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="1.21667e-05" ixy="0" ixz="0" iyy="0.0001515" iyz="0" izz="0.000160667"/>
    </inertial>
  </link>
  <link name="buttons">
    <visual>
      <origin xyz="-0.05 -0.01 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.0015"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.05 0 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.0015"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.05 0.01 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.0015"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.035 -0.01 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.0015"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.035 0 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.0015"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.035 0.01 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.0015"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.02 -0.01 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.0015"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.02 0 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.0015"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.02 0.01 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.0015"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.035 0 0.01575" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.41708e-07" ixy="0" ixz="0" iyy="3.08375e-07" iyz="0" izz="4.49333e-07"/>
    </inertial>
  </link>
  <link name="dpad">
    <visual>
      <origin xyz="0.025 0 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.0015"/></geometry>
      <material name="dpad_blue"><color rgba="0.2 0.35 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.025 0 0.01575" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="7.2375e-08" ixy="0" ixz="0" iyy="7.2375e-08" iyz="0" izz="1.44e-07"/>
    </inertial>
  </link>
  <link name="power_button">
    <visual>
      <origin xyz="0.06 0 0.01575" rpy="0 0 0"/>
      <geometry><cylinder radius="0.004" length="0.0015"/></geometry>
      <material name="power_red"><color rgba="0.8 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.06 0 0.01575" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="2.09375e-09" ixy="0" ixz="0" iyy="2.09375e-09" iyz="0" izz="4e-09"/>
    </inertial>
  </link>
  <joint name="body_to_buttons" type="fixed">
    <parent link="body"/>
    <child link="buttons"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_dpad" type="fixed">
    <parent link="body"/>
    <child link="dpad"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_power_button" type="fixed">
    <parent link="body"/>
    <child link="power_button"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
