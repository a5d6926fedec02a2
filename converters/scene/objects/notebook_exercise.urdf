<!-- notebook: a thin A4 exercise book lying flat, 29.7 x 21 x 0.5 cm, staples showing on its spine; 170 g -->
<robot name="notebook">
  <link name="pages">
    <visual>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.295 0.208 0.004"/></geometry>
      <material name="paper_white"><color rgba="0.96 0.95 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.000541" ixy="0" ixz="0" iyy="0.00108801" iyz="0" izz="0.00162861"/>
    </inertial>
  </link>
  <link name="covers">
    <visual>
      <origin xyz="0 0 0.00025" rpy="0 0 0"/>
      <geometry><box size="0.297 0.21 0.0005"/></geometry>
      <material name="cover_green"><color rgba="0.2 0.55 0.3 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.00475" rpy="0 0 0"/>
      <geometry><box size="0.297 0.21 0.0005"/></geometry>
      <material name="cover_green"><color rgba="0.2 0.55 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="7.36017e-05" ixy="0" ixz="0" iyy="0.000147117" iyz="0" izz="0.000220515"/>
    </inertial>
  </link>
  <link name="staples">
    <visual>
      <origin xyz="-0.14865 -0.05 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.0004 0.015 0.002"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.14865 0.05 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.0004 0.015 0.002"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.14865 0 0.0025" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="1.25954e-06" ixy="0" ixz="0" iyy="1.73333e-10" iyz="0" izz="1.25938e-06"/>
    </inertial>
  </link>
  <joint name="pages_to_covers" type="fixed">
    <parent link="pages"/>
    <child link="covers"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="pages_to_staples" type="fixed">
    <parent link="pages"/>
    <child link="staples"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
