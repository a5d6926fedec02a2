<!-- shaver: a rotary shaver lying on its back, 13 x 5 x 3.5 cm body, head with three round cutters; 212 g -->
<robot name="shaver">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.0175" rpy="0 0 0"/>
      <geometry><box size="0.13 0.05 0.035"/></geometry>
      <material name="body_black"><color rgba="0.12 0.12 0.14 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0175" rpy="0 0 0"/>
      <mass value="0.16"/>
      <inertia ixx="4.96667e-05" ixy="0" ixz="0" iyy="0.000241667" iyz="0" izz="0.000258667"/>
    </inertial>
  </link>
  <link name="head">
    <visual>
      <origin xyz="0.077 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.03 0.075 0.04"/></geometry>
      <material name="head_silver"><color rgba="0.7 0.7 0.72 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.077 0 0.02" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="2.40833e-05" ixy="0" ixz="0" iyy="8.33333e-06" iyz="0" izz="2.175e-05"/>
    </inertial>
  </link>
  <link name="cutters">
    <visual>
      <origin xyz="0.094 -0.022 0.026" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.013" length="0.004"/></geometry>
      <material name="cutter_steel"><color rgba="0.5 0.5 0.55 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.094 0.022 0.026" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.013" length="0.004"/></geometry>
      <material name="cutter_steel"><color rgba="0.5 0.5 0.55 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.094 0 0.014" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.013" length="0.004"/></geometry>
      <material name="cutter_steel"><color rgba="0.5 0.5 0.55 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.094 0 0.022" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="4.39167e-06" ixy="0" ixz="2.50542e-23" iyy="7.55833e-07" iyz="0" izz="3.6625e-06"/>
    </inertial>
  </link>
  <link name="switch">
    <visual>
      <origin xyz="0 0 0.0365" rpy="0 0 0"/>
      <geometry><box size="0.015 0.01 0.003"/></geometry>
      <material name="switch_blue"><color rgba="0.2 0.5 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0365" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.81667e-08" ixy="0" ixz="0" iyy="3.9e-08" iyz="0" izz="5.41667e-08"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_head" type="fixed">
    <parent link="grasp_body"/>
    <child link="head"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_body_to_cutters" type="fixed">
    <parent link="grasp_body"/>
    <child link="cutters"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_body_to_switch" type="fixed">
    <parent link="grasp_body"/>
    <child link="switch"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
