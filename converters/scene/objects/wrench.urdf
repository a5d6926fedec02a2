<!-- wrench: a 17 mm combination wrench lying flat, 12 cm shaft, open end and ring end; 18 cm long, 120 g -->
<robot name="wrench">
  <link name="grasp_shaft">
    <visual>
      <origin xyz="0 0 0.0035" rpy="0 0 0"/>
      <geometry><box size="0.12 0.016 0.006"/></geometry>
      <material name="steel_satin"><color rgba="0.6 0.62 0.65 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0035" rpy="0 0 0"/>
      <mass value="0.07"/>
      <inertia ixx="1.7e-06" ixy="0" ixz="0" iyy="8.42e-05" iyz="0" izz="8.55e-05"/>
    </inertial>
  </link>
  <link name="open_end">
    <visual>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <geometry><box size="0.03 0.034 0.007"/></geometry>
      <material name="steel_polished"><color rgba="0.78 0.79 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.015 0 0" rpy="0 0 0"/>
      <mass value="0.025"/>
      <inertia ixx="2.51e-06" ixy="0" ixz="0" iyy="1.98e-06" iyz="0" izz="4.28e-06"/>
    </inertial>
  </link>
  <link name="ring_end">
    <visual>
      <origin xyz="-0.012 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.007"/></geometry>
      <material name="steel_polished"><color rgba="0.78 0.79 0.8 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.012 0 0" rpy="0 0 0"/>
      <mass value="0.025"/>
      <inertia ixx="1.51e-06" ixy="0" ixz="0" iyy="1.51e-06" iyz="0" izz="2.81e-06"/>
    </inertial>
  </link>
  <joint name="grasp_shaft_to_open_end" type="fixed">
    <parent link="grasp_shaft"/>
    <child link="open_end"/>
    <origin xyz="0.06 0 0.0035" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_shaft_to_ring_end" type="fixed">
    <parent link="grasp_shaft"/>
    <child link="ring_end"/>
    <origin xyz="-0.06 0 0.0035" rpy="0 0 0"/>
  </joint>
</robot>
