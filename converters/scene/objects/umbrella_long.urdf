<!-- umbrella: a folded stick umbrella lying down, 6 cm x 26 cm canopy, shaft, 2.6 x 10 cm wooden handle, tip; 43 cm long; 410 g -->
<robot name="umbrella">
  <link name="canopy">
    <visual>
      <origin xyz="0 0 0.03" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.03" length="0.26"/></geometry>
      <material name="canopy_black"><color rgba="0.1 0.1 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000135" ixy="0" ixz="-9.93495e-20" iyy="0.0017575" iyz="0" izz="0.0017575"/>
    </inertial>
  </link>
  <link name="grasp_handle">
    <visual>
      <origin xyz="-0.22 0 0.03" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.013" length="0.1"/></geometry>
      <material name="handle_wood"><color rgba="0.5 0.3 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.22 0 0.03" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="6.76e-06" ixy="0" ixz="-3.87519e-21" iyy="7.00467e-05" iyz="0" izz="7.00467e-05"/>
    </inertial>
  </link>
  <link name="shaft">
    <visual>
      <origin xyz="-0.15 0 0.03" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.005" length="0.04"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.15 0 0.03" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.5e-07" ixy="0" ixz="-1.55632e-22" iyy="2.79167e-06" iyz="0" izz="2.79167e-06"/>
    </inertial>
  </link>
  <link name="tip">
    <visual>
      <origin xyz="0.145 0 0.03" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.005" length="0.03"/></geometry>
      <material name="steel"><color rgba="0.72 0.73 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.145 0 0.03" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.25e-07" ixy="0" ixz="-4.20972e-23" iyy="8.125e-07" iyz="0" izz="8.125e-07"/>
    </inertial>
  </link>
  <joint name="canopy_to_grasp_handle" type="fixed">
    <parent link="canopy"/>
    <child link="grasp_handle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="canopy_to_shaft" type="fixed">
    <parent link="canopy"/>
    <child link="shaft"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="canopy_to_tip" type="fixed">
    <parent link="canopy"/>
    <child link="tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
