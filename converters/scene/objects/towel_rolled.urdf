<!-- towel: a rolled hand towel lying down, 8 cm across, 25 cm long, a stripe near each end; 210 g -->
<robot name="towel">
  <link name="roll">
    <visual>
      <origin xyz="0 0 0.04" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
      <material name="towel_blue"><color rgba="0.3 0.5 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.00016" ixy="0" ixz="-5.88851e-20" iyy="0.00112167" iyz="0" izz="0.00112167"/>
    </inertial>
  </link>
  <link name="stripes">
    <visual>
      <origin xyz="-0.095 0 0.04" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0405" length="0.015"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.095 0 0.04" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0405" length="0.015"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="8.20125e-06" ixy="0" ixz="2.3961e-22" iyy="9.45381e-05" iyz="0" izz="9.45381e-05"/>
    </inertial>
  </link>
  <joint name="roll_to_stripes" type="fixed">
    <parent link="roll"/>
    <child link="stripes"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
