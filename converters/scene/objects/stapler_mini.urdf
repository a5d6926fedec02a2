<!-- stapler: a mini stapler, 10 x 2.6 cm base, arm above it, hinge at the back; 3 cm tall; 85 g -->
<robot name="stapler">
  <link name="base">
    <visual>
      <origin xyz="0 0 0.003" rpy="0 0 0"/>
      <geometry><box size="0.1 0.026 0.006"/></geometry>
      <material name="base_black"><color rgba="0.1 0.1 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.003" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.78e-06" ixy="0" ixz="0" iyy="2.509e-05" iyz="0" izz="2.669e-05"/>
    </inertial>
  </link>
  <link name="arm">
    <visual>
      <origin xyz="0.0025 0 0.021" rpy="0 0 0"/>
      <geometry><box size="0.095 0.024 0.018"/></geometry>
      <material name="arm_pink"><color rgba="0.9 0.4 0.6 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0025 0 0.021" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="3.75e-06" ixy="0" ixz="0" iyy="3.89542e-05" iyz="0" izz="4.00042e-05"/>
    </inertial>
  </link>
  <link name="hinge">
    <visual>
      <origin xyz="-0.044 0 0.012" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.006" length="0.026"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.044 0 0.012" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="3.26667e-07" ixy="0" ixz="0" iyy="9e-08" iyz="1.44917e-23" izz="3.26667e-07"/>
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
</robot>
