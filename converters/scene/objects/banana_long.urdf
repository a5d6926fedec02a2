<!-- banana: a long banana, seven 3 cm segments curving 8 degrees each, and a stem; 160 g -->
<robot name="banana">
  <link name="peel">
    <visual>
      <origin xyz="0.0448532 0.00209315 0.016" rpy="0 1.5708 0.14"/>
      <geometry><cylinder radius="0.016" length="0.03"/></geometry>
      <material name="banana_green_yellow"><color rgba="0.8 0.85 0.3 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.0741223 0.00833163 0.018" rpy="0 1.5708 0.28"/>
      <geometry><cylinder radius="0.018" length="0.03"/></geometry>
      <material name="banana_green_yellow"><color rgba="0.8 0.85 0.3 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.102234 0.0185934 0.0185" rpy="0 1.5708 0.42"/>
      <geometry><cylinder radius="0.0185" length="0.03"/></geometry>
      <material name="banana_green_yellow"><color rgba="0.8 0.85 0.3 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.12864 0.0326776 0.018" rpy="0 1.5708 0.56"/>
      <geometry><cylinder radius="0.018" length="0.03"/></geometry>
      <material name="banana_green_yellow"><color rgba="0.8 0.85 0.3 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.152821 0.0503086 0.0155" rpy="0 1.5708 0.7"/>
      <geometry><cylinder radius="0.0155" length="0.03"/></geometry>
      <material name="banana_green_yellow"><color rgba="0.8 0.85 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.100156 0.0217108 0.0173666" rpy="0 0 0"/>
      <mass value="0.134"/>
      <inertia ixx="5.61358e-05" ixy="-7.66989e-05" ixz="2.66919e-07" iyy="0.00019463" iyz="6.91034e-07" izz="0.000230105"/>
    </inertial>
  </link>
  <link name="tips">
    <visual>
      <origin xyz="0.015 0 0.011" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.011" length="0.03"/></geometry>
      <material name="banana_tip_green"><color rgba="0.5 0.62 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.174306 0.0711415 0.011" rpy="0 1.5708 0.84"/>
      <geometry><cylinder radius="0.011" length="0.03"/></geometry>
      <material name="banana_tip_green"><color rgba="0.5 0.62 0.2 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0946528 0.0355708 0.011" rpy="0 0 0"/>
      <mass value="0.024"/>
      <inertia ixx="3.21165e-05" ixy="-6.82664e-05" ixz="-5.48291e-23" iyy="0.000154498" iyz="-2.44852e-23" izz="0.000185162"/>
    </inertial>
  </link>
  <link name="stem">
    <visual>
      <origin xyz="0.189888 0.0906162 0.011" rpy="0 1.5708 0.98"/>
      <geometry><cylinder radius="0.004" length="0.02"/></geometry>
      <material name="banana_stem"><color rgba="0.45 0.38 0.18 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.189888 0.0906162 0.011" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="5.64639e-08" ixy="-2.71395e-08" ixz="-2.00099e-24" iyy="3.42027e-08" iyz="-2.98339e-24" izz="7.46667e-08"/>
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
