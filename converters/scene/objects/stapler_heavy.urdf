<!-- stapler: a heavy-duty stapler, 26 x 5.5 cm base, a tall arm with a grip, hinge at the back; 9 cm tall; 1240 g -->
<robot name="stapler">
  <link name="base">
    <visual>
      <origin xyz="0 0 0.006" rpy="0 0 0"/>
      <geometry><box size="0.26 0.055 0.012"/></geometry>
      <material name="base_grey"><color rgba="0.3 0.3 0.32 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.006" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000132042" ixy="0" ixz="0" iyy="0.00282267" iyz="0" izz="0.00294271"/>
    </inertial>
  </link>
  <link name="arm">
    <visual>
      <origin xyz="0.005 0 0.0475" rpy="0 0 0"/>
      <geometry><box size="0.25 0.045 0.035"/></geometry>
      <material name="arm_steel"><color rgba="0.6 0.6 0.63 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.005 0 0.0475" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0001625" ixy="0" ixz="0" iyy="0.00318625" iyz="0" izz="0.00322625"/>
    </inertial>
  </link>
  <link name="hinge">
    <visual>
      <origin xyz="-0.115 0 0.018" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.015" length="0.055"/></geometry>
      <material name="dark_grey"><color rgba="0.25 0.25 0.27 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.115 0 0.018" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.85e-05" ixy="0" ixz="0" iyy="6.75e-06" iyz="7.1948e-22" izz="1.85e-05"/>
    </inertial>
  </link>
  <link name="grip">
    <visual>
      <origin xyz="0.05 0 0.0775" rpy="0 0 0"/>
      <geometry><box size="0.1 0.04 0.025"/></geometry>
      <material name="grip_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.05 0 0.0775" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="1.48333e-05" ixy="0" ixz="0" iyy="7.08333e-05" iyz="0" izz="7.73333e-05"/>
    </inertial>
  </link>
  <joint name="base_to_arm" type="fixed">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="base_to_hinge" type="fixed">
    <parent link="base"/>
    <child link="hinge"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="base_to_grip" type="fixed">
    <parent link="base"/>
    <child link="grip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
