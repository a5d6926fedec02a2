<!-- charger: a European phone charger lying on its side, 3.6 x 4.8 x 2.6 cm, two round pins on a collar; 51 g -->
<robot name="charger">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><box size="0.036 0.048 0.026"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <mass value="0.045"/>
      <inertia ixx="1.1175e-05" ixy="0" ixz="0" iyy="7.395e-06" iyz="0" izz="1.35e-05"/>
    </inertial>
  </link>
  <link name="collar">
    <visual>
      <origin xyz="0.0205 0 0.013" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.012" length="0.005"/></geometry>
      <material name="collar_grey"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0205 0 0.013" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.44e-07" ixy="0" ixz="4.15359e-24" iyy="7.61667e-08" iyz="0" izz="7.61667e-08"/>
    </inertial>
  </link>
  <link name="pins">
    <visual>
      <origin xyz="0.0325 -0.0095 0.013" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0024" length="0.019"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0325 0.0095 0.013" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0024" length="0.019"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0325 0 0.013" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="3.7252e-07" ixy="0" ixz="-7.01559e-24" iyy="1.26093e-07" iyz="0" izz="4.87093e-07"/>
    </inertial>
  </link>
  <joint name="body_to_collar" type="fixed">
    <parent link="body"/>
    <child link="collar"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_pins" type="fixed">
    <parent link="body"/>
    <child link="pins"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
