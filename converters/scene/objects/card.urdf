<!-- card: a bank card lying flat, 8.56 x 5.4 x 0.076 cm, with a contact chip; 5 g -->
<robot name="card">
  <link name="card">
    <visual>
      <origin xyz="0 0 0.00038" rpy="0 0 0"/>
      <geometry><box size="0.0856 0.054 0.00076"/></geometry>
      <material name="card_blue"><color rgba="0.1 0.3 0.6 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.00038" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1.22e-06" ixy="0" ixz="0" iyy="3.05e-06" iyz="0" izz="4.27e-06"/>
    </inertial>
  </link>
  <link name="chip">
    <visual>
      <origin xyz="0 0 5e-05" rpy="0 0 0"/>
      <geometry><box size="0.012 0.01 0.0001"/></geometry>
      <material name="chip_gold"><color rgba="0.85 0.7 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 5e-05" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="8.33e-10" ixy="0" ixz="0" iyy="1.2e-09" iyz="0" izz="2.03e-09"/>
    </inertial>
  </link>
  <joint name="card_to_chip" type="fixed">
    <parent link="card"/>
    <child link="chip"/>
    <origin xyz="-0.025 0.005 0.00076" rpy="0 0 0"/>
  </joint>
</robot>
