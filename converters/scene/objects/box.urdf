<!-- box: a closed cardboard box, 20 x 15 x 12 cm, a strip of tape along the lid; 352 g -->
<robot name="box">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.2 0.15 0.12"/></geometry>
      <material name="cardboard"><color rgba="0.72 0.55 0.36 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00108" ixy="0" ixz="0" iyy="0.00159" iyz="0" izz="0.00182"/>
    </inertial>
  </link>
  <link name="tape">
    <visual>
      <origin xyz="0 0 0.00025" rpy="0 0 0"/>
      <geometry><box size="0.2 0.05 0.0005"/></geometry>
      <material name="packing_tape"><color rgba="0.86 0.76 0.55 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.00025" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="4.17e-07" ixy="0" ixz="0" iyy="6.67e-06" iyz="0" izz="7.08e-06"/>
    </inertial>
  </link>
  <joint name="body_to_tape" type="fixed">
    <parent link="body"/>
    <child link="tape"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
</robot>
