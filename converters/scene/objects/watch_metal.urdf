<!-- watch: a dress watch lying face up, 3.6 cm gold case, white dial, 18 cm metal bracelet; 82 g -->
<robot name="watch">
  <link name="bracelet">
    <visual>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.018 0.18 0.005"/></geometry>
      <material name="bracelet_gold"><color rgba="0.8 0.65 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.000135104" ixy="0" ixz="0" iyy="1.45417e-06" iyz="0" izz="0.00013635"/>
    </inertial>
  </link>
  <link name="case">
    <visual>
      <origin xyz="0 0 0.0045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.018" length="0.009"/></geometry>
      <material name="case_gold"><color rgba="0.85 0.7 0.35 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0045" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="2.6325e-06" ixy="0" ixz="0" iyy="2.6325e-06" iyz="0" izz="4.86e-06"/>
    </inertial>
  </link>
  <link name="dial">
    <visual>
      <origin xyz="0 0 0.0093" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0155" length="0.0006"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0093" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="6.00925e-08" ixy="0" ixz="0" iyy="6.00925e-08" iyz="0" izz="1.20125e-07"/>
    </inertial>
  </link>
  <link name="crown">
    <visual>
      <origin xyz="0.02 0 0.0045" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.002" length="0.004"/></geometry>
      <material name="crown_gold"><color rgba="0.75 0.6 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.02 0 0.0045" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="1e-09" ixy="0" ixz="-1.02054e-26" iyy="1.16667e-09" iyz="0" izz="1.16667e-09"/>
    </inertial>
  </link>
  <joint name="bracelet_to_case" type="fixed">
    <parent link="bracelet"/>
    <child link="case"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="bracelet_to_dial" type="fixed">
    <parent link="bracelet"/>
    <child link="dial"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="bracelet_to_crown" type="fixed">
    <parent link="bracelet"/>
    <child link="crown"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
