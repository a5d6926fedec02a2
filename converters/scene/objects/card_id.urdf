<!-- card: an ID card lying flat, 8.56 x 5.4 cm, a coloured header and a photo; 5 g -->
<robot name="card">
  <link name="card">
    <visual>
      <origin xyz="0 0 0.00038" rpy="0 0 0"/>
      <geometry><box size="0.0856 0.054 0.00076"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.00038" rpy="0 0 0"/>
      <mass value="0.0045"/>
      <inertia ixx="1.09372e-06" ixy="0" ixz="0" iyy="2.74798e-06" iyz="0" izz="3.84126e-06"/>
    </inertial>
  </link>
  <link name="header">
    <visual>
      <origin xyz="0 0.021 0.000785" rpy="0 0 0"/>
      <geometry><box size="0.0856 0.012 5e-05"/></geometry>
      <material name="header_blue"><color rgba="0.1 0.3 0.65 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0.021 0.000785" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="1.20002e-09" ixy="0" ixz="0" iyy="6.10614e-08" iyz="-3.76158e-41" izz="6.22613e-08"/>
    </inertial>
  </link>
  <link name="photo">
    <visual>
      <origin xyz="-0.028 -0.006 0.000785" rpy="0 0 0"/>
      <geometry><box size="0.02 0.025 5e-05"/></geometry>
      <material name="photo_skin"><color rgba="0.75 0.6 0.5 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.028 -0.006 0.000785" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="5.20835e-09" ixy="0" ixz="0" iyy="3.33335e-09" iyz="0" izz="8.54167e-09"/>
    </inertial>
  </link>
  <joint name="card_to_header" type="fixed">
    <parent link="card"/>
    <child link="header"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="card_to_photo" type="fixed">
    <parent link="card"/>
    <child link="photo"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
