<!-- badminton: a nylon shuttlecock lying on its side, yellow two-step skirt; 8.5 x 6 x 6 cm; 5 g -->
<robot name="badminton">
  <link name="cork">
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
      <material name="cork_tan"><color rgba="0.8 0.68 0.48 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="2.028e-07" ixy="0" ixz="0" iyy="2.028e-07" iyz="0" izz="2.028e-07"/>
    </inertial>
  </link>
  <link name="skirt">
    <visual>
      <origin xyz="0.026 0 0.03" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.018" length="0.03"/></geometry>
      <material name="nylon_yellow"><color rgba="0.95 0.85 0.15 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.058 0 0.03" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.03" length="0.035"/></geometry>
      <material name="nylon_yellow"><color rgba="0.95 0.85 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0504541 0 0.03" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="7.64175e-07" ixy="0" ixz="1.16766e-23" iyy="9.42536e-07" iyz="0" izz="9.42536e-07"/>
    </inertial>
  </link>
  <joint name="cork_to_skirt" type="fixed">
    <parent link="cork"/>
    <child link="skirt"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
