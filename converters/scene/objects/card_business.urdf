<!-- card: a business card lying flat, 9 x 5 cm, 0.35 mm thick, with a logo; 2 g -->
<robot name="card">
  <link name="card">
    <visual>
      <origin xyz="0 0 0.000175" rpy="0 0 0"/>
      <geometry><box size="0.09 0.05 0.00035"/></geometry>
      <material name="card_cream"><color rgba="0.92 0.9 0.82 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.000175" rpy="0 0 0"/>
      <mass value="0.0016"/>
      <inertia ixx="3.3335e-07" ixy="0" ixz="0" iyy="1.08002e-06" iyz="0" izz="1.41333e-06"/>
    </inertial>
  </link>
  <link name="logo">
    <visual>
      <origin xyz="-0.03 0.012 0.00037" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 4e-05"/></geometry>
      <material name="logo_red"><color rgba="0.7 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.03 0.012 0.00037" rpy="0 0 0"/>
      <mass value="5e-05"/>
      <inertia ixx="9.37507e-10" ixy="0" ixz="0" iyy="9.37507e-10" iyz="0" izz="1.875e-09"/>
    </inertial>
  </link>
  <joint name="card_to_logo" type="fixed">
    <parent link="card"/>
    <child link="logo"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
