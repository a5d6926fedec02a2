<!-- knife: a paring knife lying flat, 9 cm handle, 8 x 2 cm blade; 17 cm long; 60 g -->
<robot name="knife">
  <link name="grasp_handle">
    <visual>
      <origin xyz="0 0 0.008" rpy="0 0 0"/>
      <geometry><box size="0.09 0.02 0.016"/></geometry>
      <material name="handle_black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.008" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="2.18667e-06" ixy="0" ixz="0" iyy="2.78533e-05" iyz="0" izz="2.83333e-05"/>
    </inertial>
  </link>
  <link name="blade">
    <visual>
      <origin xyz="0.085 -0.002 0.00075" rpy="0 0 0"/>
      <geometry><box size="0.08 0.02 0.0015"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.085 -0.002 0.00075" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="6.70417e-07" ixy="0" ixz="0" iyy="1.06704e-05" iyz="0" izz="1.13333e-05"/>
    </inertial>
  </link>
  <joint name="grasp_handle_to_blade" type="fixed">
    <parent link="grasp_handle"/>
    <child link="blade"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
