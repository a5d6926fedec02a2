<!-- bottle: a wine bottle standing, 7.4 cm across, 30 cm tall (body, label, shoulder, neck, foil); 1108 g -->
<robot name="bottle">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.037" length="0.18"/></geometry>
      <material name="glass_green"><color rgba="0.12 0.3 0.15 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.195" rpy="0 0 0"/>
      <geometry><cylinder radius="0.026" length="0.03"/></geometry>
      <material name="glass_green"><color rgba="0.12 0.3 0.15 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <geometry><cylinder radius="0.014" length="0.06"/></geometry>
      <material name="glass_green"><color rgba="0.12 0.3 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.103982" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.00471063" ixy="0" ixz="0" iyy="0.00471063" iyz="0" izz="0.000697945"/>
    </inertial>
  </link>
  <link name="label">
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0375" length="0.07"/></geometry>
      <material name="label_cream"><color rgba="0.9 0.85 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="2.27969e-06" ixy="0" ixz="0" iyy="2.27969e-06" iyz="0" izz="2.10938e-06"/>
    </inertial>
  </link>
  <link name="foil">
    <visual>
      <origin xyz="0 0 0.285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.03"/></geometry>
      <material name="foil_red"><color rgba="0.55 0.08 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.285" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="6.5625e-07" ixy="0" ixz="0" iyy="6.5625e-07" iyz="0" izz="5.625e-07"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_label" type="fixed">
    <parent link="grasp_body"/>
    <child link="label"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_body_to_foil" type="fixed">
    <parent link="grasp_body"/>
    <child link="foil"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
