<!-- wrist developer: a silicone grip ring lying flat, 7 cm across, 1.6 cm thick, the hole drawn darker; 60 g -->
<robot name="wrist developer">
  <link name="ring">
    <visual>
      <origin xyz="0 0 0.008" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.016"/></geometry>
      <material name="silicone_orange"><color rgba="0.9 0.45 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.008" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.9655e-05" ixy="0" ixz="0" iyy="1.9655e-05" iyz="0" izz="3.675e-05"/>
    </inertial>
  </link>
  <link name="hole">
    <visual>
      <origin xyz="0 0 0.00825" rpy="0 0 0"/>
      <geometry><cylinder radius="0.022" length="0.0165"/></geometry>
      <material name="hole_shadow"><color rgba="0.2 0.18 0.16 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.00825" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="7.18437e-08" ixy="0" ixz="0" iyy="7.18437e-08" iyz="0" izz="1.21e-07"/>
    </inertial>
  </link>
  <joint name="ring_to_hole" type="fixed">
    <parent link="ring"/>
    <child link="hole"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
