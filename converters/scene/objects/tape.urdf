<!-- tape: a roll of 48 mm packing tape lying flat, 10 cm across, on a 7.6 cm cardboard core; 150 g -->
<robot name="tape">
  <link name="roll">
    <visual>
      <origin xyz="0 0 0.024" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.048"/></geometry>
      <material name="tape_tan"><color rgba="0.8 0.65 0.4 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.024" rpy="0 0 0"/>
      <mass value="0.13"/>
      <inertia ixx="0.000106" ixy="0" ixz="0" iyy="0.000106" iyz="0" izz="0.000163"/>
    </inertial>
  </link>
  <link name="core">
    <visual>
      <origin xyz="0 0 0.02425" rpy="0 0 0"/>
      <geometry><cylinder radius="0.038" length="0.0485"/></geometry>
      <material name="core_cardboard"><color rgba="0.55 0.42 0.28 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.02425" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="1.11e-05" ixy="0" ixz="0" iyy="1.11e-05" iyz="0" izz="1.44e-05"/>
    </inertial>
  </link>
  <joint name="roll_to_core" type="fixed">
    <parent link="roll"/>
    <child link="core"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
