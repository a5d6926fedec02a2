<!-- cup: a paper coffee cup standing, tapered (three stacked cylinders, 5.6 to 7.2 cm across) with a rolled rim; 9.4 cm tall; 15 g -->
<robot name="cup">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.03"/></geometry>
      <material name="paper_print"><color rgba="0.2 0.45 0.3 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.03"/></geometry>
      <material name="paper_print"><color rgba="0.2 0.45 0.3 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.036" length="0.03"/></geometry>
      <material name="paper_print"><color rgba="0.2 0.45 0.3 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0499485" rpy="0 0 0"/>
      <mass value="0.013"/>
      <inertia ixx="1.1997e-05" ixy="0" ixz="0" iyy="1.1997e-05" iyz="0" izz="7.00016e-06"/>
    </inertial>
  </link>
  <link name="rim">
    <visual>
      <origin xyz="0 0 0.092" rpy="0 0 0"/>
      <geometry><cylinder radius="0.038" length="0.004"/></geometry>
      <material name="white"><color rgba="0.95 0.95 0.93 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.092" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="7.24667e-07" ixy="0" ixz="0" iyy="7.24667e-07" iyz="0" izz="1.444e-06"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_rim" type="fixed">
    <parent link="grasp_body"/>
    <child link="rim"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
