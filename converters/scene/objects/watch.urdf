<!-- watch: a wristwatch lying face up, 4 cm steel case 1.1 cm thick, dial, crown, 22 cm open leather strap; 52 g -->
<robot name="watch">
  <link name="strap">
    <visual>
      <origin xyz="0 0 0.0015" rpy="0 0 0"/>
      <geometry><box size="0.02 0.22 0.003"/></geometry>
      <material name="strap_leather"><color rgba="0.08 0.06 0.05 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0015" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="6.05e-05" ixy="0" ixz="0" iyy="5.11e-07" iyz="0" izz="6.1e-05"/>
    </inertial>
  </link>
  <link name="case">
    <visual>
      <origin xyz="0 0 0.0055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.011"/></geometry>
      <material name="case_steel"><color rgba="0.75 0.75 0.77 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0055" rpy="0 0 0"/>
      <mass value="0.035"/>
      <inertia ixx="3.85e-06" ixy="0" ixz="0" iyy="3.85e-06" iyz="0" izz="7e-06"/>
    </inertial>
  </link>
  <link name="dial">
    <visual>
      <origin xyz="0 0 0.0004" rpy="0 0 0"/>
      <geometry><cylinder radius="0.017" length="0.0008"/></geometry>
      <material name="dial_white"><color rgba="0.95 0.95 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0004" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="7.23e-08" ixy="0" ixz="0" iyy="7.23e-08" iyz="0" izz="1.45e-07"/>
    </inertial>
  </link>
  <link name="crown">
    <visual>
      <origin xyz="0.002 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.002" length="0.004"/></geometry>
      <material name="crown_steel"><color rgba="0.7 0.7 0.72 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.002 0 0" rpy="0 1.5708 0"/>
      <mass value="0.0005"/>
      <inertia ixx="1.17e-09" ixy="0" ixz="0" iyy="1.17e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <joint name="strap_to_case" type="fixed">
    <parent link="strap"/>
    <child link="case"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="case_to_dial" type="fixed">
    <parent link="case"/>
    <child link="dial"/>
    <origin xyz="0 0 0.011" rpy="0 0 0"/>
  </joint>
  <joint name="case_to_crown" type="fixed">
    <parent link="case"/>
    <child link="crown"/>
    <origin xyz="0.02 0 0.0055" rpy="0 0 0"/>
  </joint>
</robot>
