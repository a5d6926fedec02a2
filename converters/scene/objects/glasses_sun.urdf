<!-- glasses: sunglasses standing unfolded, two 5.8 cm dark lenses in a thick frame, 14 cm temples; 30 g -->
<robot name="glasses">
  <link name="bridge">
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.016 0.004 0.006"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="8.66667e-09" ixy="0" ixz="0" iyy="4.86667e-08" iyz="0" izz="4.53333e-08"/>
    </inertial>
  </link>
  <link name="rims">
    <visual>
      <origin xyz="-0.038 0 0.029" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.029" length="0.004"/></geometry>
      <material name="frame_tortoise"><color rgba="0.35 0.2 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.038 0 0.029" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.029" length="0.004"/></geometry>
      <material name="frame_tortoise"><color rgba="0.35 0.2 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.029" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.11583e-06" ixy="0" ixz="0" iyy="1.8645e-05" iyz="-1.27925e-22" izz="1.65558e-05"/>
    </inertial>
  </link>
  <link name="lenses">
    <visual>
      <origin xyz="-0.038 0 0.029" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.026" length="0.0045"/></geometry>
      <material name="lens_dark"><color rgba="0.1 0.12 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.038 0 0.029" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.026" length="0.0045"/></geometry>
      <material name="lens_dark"><color rgba="0.1 0.12 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.029" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.70688e-06" ixy="0" ixz="0" iyy="1.782e-05" iyz="-1.02449e-22" izz="1.61469e-05"/>
    </inertial>
  </link>
  <link name="temples">
    <visual>
      <origin xyz="-0.065 0.072 0.0385" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.14 0.005"/></geometry>
      <material name="temple_black"><color rgba="0.12 0.1 0.08 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.065 0.072 0.0385" rpy="0 0 0"/>
      <geometry><box size="0.0035 0.14 0.005"/></geometry>
      <material name="temple_black"><color rgba="0.12 0.1 0.08 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0.072 0.0385" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="1.30833e-05" ixy="0" ixz="0" iyy="3.38248e-05" iyz="0" izz="4.68748e-05"/>
    </inertial>
  </link>
  <joint name="bridge_to_rims" type="fixed">
    <parent link="bridge"/>
    <child link="rims"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="bridge_to_lenses" type="fixed">
    <parent link="bridge"/>
    <child link="lenses"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="bridge_to_temples" type="fixed">
    <parent link="bridge"/>
    <child link="temples"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
