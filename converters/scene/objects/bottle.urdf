<!-- bottle: a full 500 ml water bottle standing, 6.7 cm across, 21 cm tall (body, label, shoulder, neck, cap); 523 g -->
<robot name="bottle">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.033" length="0.15"/></geometry>
      <material name="pet_clear_blue"><color rgba="0.62 0.8 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.505"/>
      <inertia ixx="0.00108" ixy="0" ixz="0" iyy="0.00108" iyz="0" izz="0.000275"/>
    </inertial>
  </link>
  <link name="label">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0335" length="0.06"/></geometry>
      <material name="label_blue"><color rgba="0.1 0.4 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.16e-06" ixy="0" ixz="0" iyy="1.16e-06" iyz="0" izz="1.12e-06"/>
    </inertial>
  </link>
  <link name="shoulder">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.024" length="0.025"/></geometry>
      <material name="pet_clear_blue"><color rgba="0.62 0.8 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.96e-06" ixy="0" ixz="0" iyy="1.96e-06" iyz="0" izz="2.88e-06"/>
    </inertial>
  </link>
  <link name="neck">
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.013" length="0.02"/></geometry>
      <material name="pet_clear_blue"><color rgba="0.62 0.8 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="3.02e-07" ixy="0" ixz="0" iyy="3.02e-07" iyz="0" izz="3.38e-07"/>
    </inertial>
  </link>
  <link name="cap">
    <visual>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.015"/></geometry>
      <material name="cap_white"><color rgba="0.95 0.95 0.95 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0075" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.5e-07" ixy="0" ixz="0" iyy="1.5e-07" iyz="0" izz="2.25e-07"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_label" type="fixed">
    <parent link="grasp_body"/>
    <child link="label"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_body_to_shoulder" type="fixed">
    <parent link="grasp_body"/>
    <child link="shoulder"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>
  <joint name="shoulder_to_neck" type="fixed">
    <parent link="shoulder"/>
    <child link="neck"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <joint name="neck_to_cap" type="fixed">
    <parent link="neck"/>
    <child link="cap"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
</robot>
