<!-- towel: a folded bath towel, 30 x 22 x 6 cm, a woven border along one side; 505 g -->
<robot name="towel">
  <link name="layers">
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.3 0.22 0.06"/></geometry>
      <material name="towel_white"><color rgba="0.93 0.92 0.88 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00216667" ixy="0" ixz="0" iyy="0.0039" iyz="0" izz="0.00576667"/>
    </inertial>
  </link>
  <link name="border">
    <visual>
      <origin xyz="0 0.11025 0.03" rpy="0 0 0"/>
      <geometry><box size="0.3 0.0005 0.02"/></geometry>
      <material name="border_grey"><color rgba="0.6 0.6 0.62 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0.11025 0.03" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1.66771e-07" ixy="0" ixz="0" iyy="3.76667e-05" iyz="0" izz="3.75001e-05"/>
    </inertial>
  </link>
  <joint name="layers_to_border" type="fixed">
    <parent link="layers"/>
    <child link="border"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
