<!-- mobile phone: a folded flip phone lying flat, 10.5 x 5.3 x 1.9 cm, hinge, a small screen on its end; 122 g -->
<robot name="mobile phone">
  <link name="lower">
    <visual>
      <origin xyz="0 0 0.00475" rpy="0 0 0"/>
      <geometry><box size="0.105 0.053 0.0095"/></geometry>
      <material name="phone_silver"><color rgba="0.7 0.7 0.72 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.00475" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.44963e-05" ixy="0" ixz="0" iyy="5.55762e-05" iyz="0" izz="6.917e-05"/>
    </inertial>
  </link>
  <link name="upper">
    <visual>
      <origin xyz="0.005 0 0.01425" rpy="0 0 0"/>
      <geometry><box size="0.095 0.053 0.0095"/></geometry>
      <material name="phone_dark"><color rgba="0.25 0.25 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.005 0 0.01425" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.20802e-05" ixy="0" ixz="0" iyy="3.79802e-05" iyz="0" izz="4.93083e-05"/>
    </inertial>
  </link>
  <link name="hinge">
    <visual>
      <origin xyz="-0.0475 0 0.0095" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.053"/></geometry>
      <material name="dark_grey"><color rgba="0.25 0.25 0.27 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.0475 0 0.0095" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.56646e-06" ixy="0" ixz="0" iyy="4.5125e-07" iyz="1.29519e-22" izz="2.56646e-06"/>
    </inertial>
  </link>
  <link name="outer_screen">
    <visual>
      <origin xyz="0.0527 0 0.014" rpy="0 0 0"/>
      <geometry><box size="0.0006 0.03 0.005"/></geometry>
      <material name="black"><color rgba="0.08 0.08 0.09 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0527 0 0.014" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="1.54167e-07" ixy="0" ixz="0" iyy="4.22667e-09" iyz="0" izz="1.5006e-07"/>
    </inertial>
  </link>
  <joint name="lower_to_upper" type="fixed">
    <parent link="lower"/>
    <child link="upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="lower_to_hinge" type="fixed">
    <parent link="lower"/>
    <child link="hinge"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="lower_to_outer_screen" type="fixed">
    <parent link="lower"/>
    <child link="outer_screen"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
