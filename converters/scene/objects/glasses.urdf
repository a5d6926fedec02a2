<!-- glasses: eyeglasses standing unfolded on their rims and temple tips, two 4.8 cm rims with lenses, a bridge, 14 cm temples; 11 x 14 x 5 cm, 25 g -->
<robot name="glasses">
  <link name="bridge">
    <visual>
      <origin xyz="0 0 0.036" rpy="0 0 0"/>
      <geometry><box size="0.02 0.003 0.004"/></geometry>
      <material name="acetate_black"><color rgba="0.05 0.05 0.05 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.036" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="2.08e-09" ixy="0" ixz="0" iyy="3.47e-08" iyz="0" izz="3.41e-08"/>
    </inertial>
  </link>
  <link name="rim_left">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.024" length="0.003"/></geometry>
      <material name="acetate_black"><color rgba="0.05 0.05 0.05 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="5.79e-07" ixy="0" ixz="0" iyy="5.79e-07" iyz="0" izz="1.15e-06"/>
    </inertial>
  </link>
  <link name="lens_left">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.021" length="0.0035"/></geometry>
      <material name="lens_clear"><color rgba="0.75 0.85 0.9 0.4"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="5.56e-07" ixy="0" ixz="0" iyy="5.56e-07" iyz="0" izz="1.1e-06"/>
    </inertial>
  </link>
  <link name="rim_right">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.024" length="0.003"/></geometry>
      <material name="acetate_black"><color rgba="0.05 0.05 0.05 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="5.79e-07" ixy="0" ixz="0" iyy="5.79e-07" iyz="0" izz="1.15e-06"/>
    </inertial>
  </link>
  <link name="lens_right">
    <visual>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.021" length="0.0035"/></geometry>
      <material name="lens_clear"><color rgba="0.75 0.85 0.9 0.4"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="1.5708 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="5.56e-07" ixy="0" ixz="0" iyy="5.56e-07" iyz="0" izz="1.1e-06"/>
    </inertial>
  </link>
  <link name="temple_left">
    <visual>
      <origin xyz="0 0.0715 0" rpy="0 0 0"/>
      <geometry><box size="0.003 0.143 0.004"/></geometry>
      <material name="acetate_black"><color rgba="0.05 0.05 0.05 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0.0715 0" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="5.12e-06" ixy="0" ixz="0" iyy="6.25e-09" iyz="0" izz="5.11e-06"/>
    </inertial>
  </link>
  <link name="temple_right">
    <visual>
      <origin xyz="0 0.0715 0" rpy="0 0 0"/>
      <geometry><box size="0.003 0.143 0.004"/></geometry>
      <material name="acetate_black"><color rgba="0.05 0.05 0.05 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0.0715 0" rpy="0 0 0"/>
      <mass value="0.003"/>
      <inertia ixx="5.12e-06" ixy="0" ixz="0" iyy="6.25e-09" iyz="0" izz="5.11e-06"/>
    </inertial>
  </link>
  <joint name="bridge_to_rim_left" type="fixed">
    <parent link="bridge"/>
    <child link="rim_left"/>
    <origin xyz="-0.032 0 0.024" rpy="0 0 0"/>
  </joint>
  <joint name="rim_left_to_lens_left" type="fixed">
    <parent link="rim_left"/>
    <child link="lens_left"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="bridge_to_rim_right" type="fixed">
    <parent link="bridge"/>
    <child link="rim_right"/>
    <origin xyz="0.032 0 0.024" rpy="0 0 0"/>
  </joint>
  <joint name="rim_right_to_lens_right" type="fixed">
    <parent link="rim_right"/>
    <child link="lens_right"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="bridge_to_temple_left" type="fixed">
    <parent link="bridge"/>
    <child link="temple_left"/>
    <origin xyz="-0.0545 0.0015 0.036" rpy="-0.238 0 0"/>
  </joint>
  <joint name="bridge_to_temple_right" type="fixed">
    <parent link="bridge"/>
    <child link="temple_right"/>
    <origin xyz="0.0545 0.0015 0.036" rpy="-0.238 0 0"/>
  </joint>
</robot>
