<!-- wrench: a double open-end wrench lying flat, 11 cm shaft, an open end at each end; 16 cm long; 100 g -->
<robot name="wrench">
  <link name="grasp_shaft">
    <visual>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <geometry><box size="0.11 0.014 0.005"/></geometry>
      <material name="chrome"><color rgba="0.78 0.78 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0025" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.105e-06" ixy="0" ixz="0" iyy="6.0625e-05" iyz="0" izz="6.148e-05"/>
    </inertial>
  </link>
  <link name="ends">
    <visual>
      <origin xyz="0.068 0 0.003" rpy="0 0 0"/>
      <geometry><box size="0.026 0.03 0.006"/></geometry>
      <material name="end_chrome"><color rgba="0.66 0.67 0.7 1"/></material>
    </visual>
    <visual>
      <origin xyz="-0.066 0 0.003" rpy="0 0 0"/>
      <geometry><box size="0.022 0.026 0.006"/></geometry>
      <material name="end_chrome"><color rgba="0.66 0.67 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.0113077 0 0.003" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="2.8041e-06" ixy="0" ixz="0" iyy="0.000177413" iyz="0" izz="0.000179977"/>
    </inertial>
  </link>
  <joint name="grasp_shaft_to_ends" type="fixed">
    <parent link="grasp_shaft"/>
    <child link="ends"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
