<!-- toothbrush: an electric toothbrush lying flat, 2.8 x 17 cm handle, neck and a round brush head; 23 cm long; 129 g -->
<robot name="toothbrush">
  <link name="grasp_handle">
    <visual>
      <origin xyz="0 0 0.014" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.014" length="0.17"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.014" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="1.176e-05" ixy="0" ixz="-1.73361e-20" iyy="0.00029488" iyz="0" izz="0.00029488"/>
    </inertial>
  </link>
  <link name="neck">
    <visual>
      <origin xyz="0.11 0 0.014" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.005" length="0.05"/></geometry>
      <material name="neck_white"><color rgba="0.85 0.88 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.11 0 0.014" rpy="0 0 0"/>
      <mass value="0.006"/>
      <inertia ixx="7.5e-08" ixy="0" ixz="-7.42442e-23" iyy="1.2875e-06" iyz="0" izz="1.2875e-06"/>
    </inertial>
  </link>
  <link name="bristles">
    <visual>
      <origin xyz="0.128 0 0.0185" rpy="0 0 0"/>
      <geometry><cylinder radius="0.007" length="0.009"/></geometry>
      <material name="bristles_blue"><color rgba="0.3 0.55 0.85 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.128 0 0.0185" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="3.8e-08" ixy="0" ixz="0" iyy="3.8e-08" iyz="0" izz="4.9e-08"/>
    </inertial>
  </link>
  <link name="button">
    <visual>
      <origin xyz="0.03 0 0.028" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0045" length="0.002"/></geometry>
      <material name="button_grey"><color rgba="0.4 0.4 0.45 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.03 0 0.028" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="5.39583e-09" ixy="0" ixz="0" iyy="5.39583e-09" iyz="0" izz="1.0125e-08"/>
    </inertial>
  </link>
  <joint name="grasp_handle_to_neck" type="fixed">
    <parent link="grasp_handle"/>
    <child link="neck"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_handle_to_bristles" type="fixed">
    <parent link="grasp_handle"/>
    <child link="bristles"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_handle_to_button" type="fixed">
    <parent link="grasp_handle"/>
    <child link="button"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
