<!-- notebook: a hardcover A5 notebook, 21.5 x 15 x 2 cm, covers proud of the pages, a cloth spine; 370 g -->
<robot name="notebook">
  <link name="pages">
    <visual>
      <origin xyz="0.002 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.208 0.144 0.016"/></geometry>
      <material name="paper_cream"><color rgba="0.93 0.9 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.002 0 0.01" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0005248" ixy="0" ixz="0" iyy="0.001088" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <link name="covers">
    <visual>
      <origin xyz="0 0 0.001" rpy="0 0 0"/>
      <geometry><box size="0.215 0.15 0.002"/></geometry>
      <material name="cover_black"><color rgba="0.1 0.1 0.12 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><box size="0.215 0.15 0.002"/></geometry>
      <material name="cover_black"><color rgba="0.1 0.1 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="0.00011738" ixy="0" ixz="0" iyy="0.000236005" iyz="0" izz="0.000343625"/>
    </inertial>
  </link>
  <link name="spine">
    <visual>
      <origin xyz="-0.109 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.004 0.15 0.02"/></geometry>
      <material name="spine_red"><color rgba="0.55 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.109 0 0.01" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.90833e-05" ixy="0" ixz="0" iyy="3.46667e-07" iyz="0" izz="1.87633e-05"/>
    </inertial>
  </link>
  <joint name="pages_to_covers" type="fixed">
    <parent link="pages"/>
    <child link="covers"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="pages_to_spine" type="fixed">
    <parent link="pages"/>
    <child link="spine"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
