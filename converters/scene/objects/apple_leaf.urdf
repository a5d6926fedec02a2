<!-- apple: a green apple, a sphere of radius 3.8 cm with a stem and a leaf; 7.6 cm across; 171 g -->
<robot name="apple">
  <link name="fruit">
    <visual>
      <origin xyz="0 0 0.038" rpy="0 0 0"/>
      <geometry><sphere radius="0.038"/></geometry>
      <material name="apple_green"><color rgba="0.55 0.75 0.2 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.038" rpy="0 0 0"/>
      <mass value="0.17"/>
      <inertia ixx="9.8192e-05" ixy="0" ixz="0" iyy="9.8192e-05" iyz="0" izz="9.8192e-05"/>
    </inertial>
  </link>
  <link name="stem">
    <visual>
      <origin xyz="0 0 0.079" rpy="0 0 0"/>
      <geometry><cylinder radius="0.002" length="0.014"/></geometry>
      <material name="stem_brown"><color rgba="0.4 0.26 0.13 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.079" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="8.66667e-09" ixy="0" ixz="0" iyy="8.66667e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <link name="leaf">
    <visual>
      <origin xyz="0.012 0 0.081" rpy="0 -0.35 0"/>
      <geometry><box size="0.026 0.012 0.001"/></geometry>
      <material name="leaf_green"><color rgba="0.2 0.5 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.012 0 0.081" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="9.34857e-09" ixy="0" ixz="-9.05931e-09" iyy="2.82083e-08" iyz="0" izz="3.08598e-08"/>
    </inertial>
  </link>
  <joint name="fruit_to_stem" type="fixed">
    <parent link="fruit"/>
    <child link="stem"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="fruit_to_leaf" type="fixed">
    <parent link="fruit"/>
    <child link="leaf"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
