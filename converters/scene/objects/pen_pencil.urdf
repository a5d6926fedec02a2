<!-- pen: a pencil lying flat, 17.5 cm long, 0.7 cm across, sharpened, with a ferrule and an eraser; 5 g -->
<robot name="pen">
  <link name="body">
    <visual>
      <origin xyz="0 0 0.0035" rpy="0 0 0"/>
      <geometry><box size="0.15 0.007 0.007"/></geometry>
      <material name="pencil_yellow"><color rgba="0.95 0.75 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0035" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="3.26667e-08" ixy="0" ixz="0" iyy="7.51633e-06" iyz="0" izz="7.51633e-06"/>
    </inertial>
  </link>
  <link name="wood_tip">
    <visual>
      <origin xyz="0.081 0 0.0035" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.003" length="0.012"/></geometry>
      <material name="wood"><color rgba="0.85 0.68 0.45 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.081 0 0.0035" rpy="0 0 0"/>
      <mass value="0.0004"/>
      <inertia ixx="1.8e-09" ixy="0" ixz="-2.38806e-25" iyy="5.7e-09" iyz="0" izz="5.7e-09"/>
    </inertial>
  </link>
  <link name="lead">
    <visual>
      <origin xyz="0.089 0 0.0035" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.001" length="0.004"/></geometry>
      <material name="graphite"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0.089 0 0.0035" rpy="0 0 0"/>
      <mass value="0.0001"/>
      <inertia ixx="5e-11" ixy="0" ixz="-6.6335e-27" iyy="1.58333e-10" iyz="0" izz="1.58333e-10"/>
    </inertial>
  </link>
  <link name="ferrule">
    <visual>
      <origin xyz="-0.078 0 0.0037" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0037" length="0.006"/></geometry>
      <material name="ferrule_silver"><color rgba="0.75 0.75 0.7 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.078 0 0.0037" rpy="0 0 0"/>
      <mass value="0.0005"/>
      <inertia ixx="3.4225e-09" ixy="0" ixz="1.29353e-26" iyy="3.21125e-09" iyz="0" izz="3.21125e-09"/>
    </inertial>
  </link>
  <link name="eraser">
    <visual>
      <origin xyz="-0.0845 0 0.0037" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.0035" length="0.007"/></geometry>
      <material name="eraser_pink"><color rgba="0.9 0.5 0.55 1"/></material>
    </visual>
    <inertial>
      <origin xyz="-0.0845 0 0.0037" rpy="0 0 0"/>
      <mass value="0.0004"/>
      <inertia ixx="2.45e-09" ixy="0" ixz="-2.50032e-26" iyy="2.85833e-09" iyz="0" izz="2.85833e-09"/>
    </inertial>
  </link>
  <joint name="body_to_wood_tip" type="fixed">
    <parent link="body"/>
    <child link="wood_tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_lead" type="fixed">
    <parent link="body"/>
    <child link="lead"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_ferrule" type="fixed">
    <parent link="body"/>
    <child link="ferrule"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="body_to_eraser" type="fixed">
    <parent link="body"/>
    <child link="eraser"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
