<!-- glasses: reading glasses folded and lying on their lenses, two 4.4 cm rims, temples folded across; 21 g -->
<robot name="glasses">
  <link name="rims">
    <visual>
      <origin xyz="-0.025 0 0.0015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.022" length="0.003"/></geometry>
      <material name="frame_red"><color rgba="0.6 0.1 0.12 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.025 0 0.0015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.022" length="0.003"/></geometry>
      <material name="frame_red"><color rgba="0.6 0.1 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0015" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="7.305e-07" ixy="0" ixz="0" iyy="4.4805e-06" iyz="0" izz="5.202e-06"/>
    </inertial>
  </link>
  <link name="lenses">
    <visual>
      <origin xyz="-0.025 0 0.0016" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0195" length="0.0032"/></geometry>
      <material name="lens_clear"><color rgba="0.82 0.88 0.9 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.025 0 0.0016" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0195" length="0.0032"/></geometry>
      <material name="lens_clear"><color rgba="0.82 0.88 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0016" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="7.67327e-07" ixy="0" ixz="0" iyy="5.76733e-06" iyz="0" izz="6.521e-06"/>
    </inertial>
  </link>
  <link name="bridge">
    <visual>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.01 0.003 0.003"/></geometry>
      <material name="bridge_silver"><color rgba="0.7 0.7 0.72 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1.5e-09" ixy="0" ixz="0" iyy="9.08333e-09" iyz="0" izz="9.08333e-09"/>
    </inertial>
  </link>
  <link name="temples">
    <visual>
      <origin xyz="0 -0.01 0.005" rpy="0 0 0"/>
      <geometry><box size="0.095 0.003 0.003"/></geometry>
      <material name="temple_red"><color rgba="0.5 0.08 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.01 0.008" rpy="0 0 0"/>
      <geometry><box size="0.095 0.003 0.003"/></geometry>
      <material name="temple_red"><color rgba="0.5 0.08 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0065" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="6.225e-07" ixy="0" ixz="0" iyy="4.5305e-06" iyz="-9e-08" izz="5.117e-06"/>
    </inertial>
  </link>
  <joint name="rims_to_lenses" type="fixed">
    <parent link="rims"/>
    <child link="lenses"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="rims_to_bridge" type="fixed">
    <parent link="rims"/>
    <child link="bridge"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="rims_to_temples" type="fixed">
    <parent link="rims"/>
    <child link="temples"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
