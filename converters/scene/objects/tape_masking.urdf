<!-- tape: a roll of 25 mm masking tape lying flat, 9.5 cm across, on a 7.6 cm core; 78 g -->
<robot name="tape">
  <link name="roll">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0475" length="0.025"/></geometry>
      <material name="masking_beige"><color rgba="0.9 0.85 0.65 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.07"/>
      <inertia ixx="4.31302e-05" ixy="0" ixz="0" iyy="4.31302e-05" iyz="0" izz="7.89688e-05"/>
    </inertial>
  </link>
  <link name="core">
    <visual>
      <origin xyz="0 0 0.01275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.038" length="0.0255"/></geometry>
      <material name="core_cardboard"><color rgba="0.55 0.42 0.28 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.01275" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.3215e-06" ixy="0" ixz="0" iyy="3.3215e-06" iyz="0" izz="5.776e-06"/>
    </inertial>
  </link>
  <joint name="roll_to_core" type="fixed">
    <parent link="roll"/>
    <child link="core"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
