<!-- pen: a marker pen lying flat, 13.5 cm long, 1.8 cm across, a cap with a clip; 18 g -->
<robot name="pen">
  <link name="barrel">
    <visual>
      <origin xyz="0 0 0.009" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0085" length="0.095"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.009" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="4.335e-07" ixy="0" ixz="-5.3935e-22" iyy="9.24175e-06" iyz="0" izz="9.24175e-06"/>
    </inertial>
  </link>
  <link name="cap">
    <visual>
      <origin xyz="0.0675 0 0.009" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.009" length="0.04"/></geometry>
      <material name="cap_black"><color rgba="0.08 0.08 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.063 0 0.0195" rpy="0 0 0"/>
      <geometry><box size="0.03 0.003 0.003"/></geometry>
      <material name="cap_black"><color rgba="0.08 0.08 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0673837 0 0.00927132" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="2.11338e-07" ixy="0" ixz="5.94704e-09" iyy="7.74286e-07" iyz="0" izz="7.60409e-07"/>
    </inertial>
  </link>
  <link name="end_plug">
    <visual>
      <origin xyz="-0.0505 0 0.009" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.007" length="0.006"/></geometry>
      <material name="plug_black"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.0505 0 0.009" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="2.45e-08" ixy="0" ixz="5.66399e-25" iyy="1.525e-08" iyz="0" izz="1.525e-08"/>
    </inertial>
  </link>
  <joint name="barrel_to_cap" type="fixed">
    <parent link="barrel"/>
    <child link="cap"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="barrel_to_end_plug" type="fixed">
    <parent link="barrel"/>
    <child link="end_plug"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
