<!-- banana: a small banana, five 2.6 cm segments curving 16 degrees each, and a stem; 80 g -->
<robot name="banana">
  <link name="peel">
    <visual>
      <origin xyz="0.0384937 0.00359262 0.015" rpy="0 1.5708 0.28"/>
      <geometry><cylinder radius="0.015" length="0.026"/></geometry>
      <material name="banana_yellow"><color rgba="0.95 0.85 0.3 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0620018 0.0140907 0.016" rpy="0 1.5708 0.56"/>
      <geometry><cylinder radius="0.016" length="0.026"/></geometry>
      <material name="banana_yellow"><color rgba="0.95 0.85 0.3 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0816931 0.0306764 0.0145" rpy="0 1.5708 0.84"/>
      <geometry><cylinder radius="0.0145" length="0.026"/></geometry>
      <material name="banana_yellow"><color rgba="0.95 0.85 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0603393 0.0157183 0.0152183" rpy="0 0 0"/>
      <mass value="0.066"/>
      <inertia ixx="1.53864e-05" ixy="-1.19903e-05" ixz="1.73698e-07" iyy="2.70564e-05" iyz="1.89922e-07" izz="3.47344e-05"/>
    </inertial>
  </link>
  <link name="tips">
    <visual>
      <origin xyz="0.013 0 0.01" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.01" length="0.026"/></geometry>
      <material name="banana_tip"><color rgba="0.6 0.7 0.25 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.096034 0.0520581 0.01" rpy="0 1.5708 1.12"/>
      <geometry><cylinder radius="0.01" length="0.026"/></geometry>
      <material name="banana_tip"><color rgba="0.6 0.7 0.25 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.054517 0.0260291 0.01" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="8.88246e-06" ixy="-1.30415e-05" ixz="-1.65271e-23" iyy="2.15076e-05" iyz="-1.03617e-23" izz="2.97901e-05"/>
    </inertial>
  </link>
  <link name="stem">
    <visual>
      <origin xyz="0.103398 0.0736139 0.01" rpy="0 1.5708 1.4"/>
      <geometry><cylinder radius="0.004" length="0.02"/></geometry>
      <material name="banana_stem"><color rgba="0.45 0.38 0.18 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.103398 0.0736139 0.01" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="7.29719e-08" ixy="-9.82632e-09" ixz="-6.10573e-25" iyy="1.76948e-08" iyz="-3.54003e-24" izz="7.46667e-08"/>
    </inertial>
  </link>
  <joint name="peel_to_tips" type="fixed">
    <parent link="peel"/>
    <child link="tips"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="peel_to_stem" type="fixed">
    <parent link="peel"/>
    <child link="stem"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
