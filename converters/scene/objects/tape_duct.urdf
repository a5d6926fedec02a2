<!-- tape: a roll of 50 mm duct tape lying flat, 11 cm across, on a 7.6 cm core; 215 g -->
<robot name="tape">
  <link name="roll">
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.05"/></geometry>
      <material name="duct_silver"><color rgba="0.62 0.63 0.65 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.000192917" ixy="0" ixz="0" iyy="0.000192917" iyz="0" izz="0.0003025"/>
    </inertial>
  </link>
  <link name="core">
    <visual>
      <origin xyz="0 0 0.02525" rpy="0 0 0"/>
      <geometry><cylinder radius="0.038" length="0.0505"/></geometry>
      <material name="core_cardboard"><color rgba="0.55 0.42 0.28 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.02525" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="8.60281e-06" ixy="0" ixz="0" iyy="8.60281e-06" iyz="0" izz="1.083e-05"/>
    </inertial>
  </link>
  <joint name="roll_to_core" type="fixed">
    <parent link="roll"/>
    <child link="core"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
