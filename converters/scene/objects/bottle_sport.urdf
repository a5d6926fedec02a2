<!-- bottle: a sports bottle standing, 7.4 cm across with a grip waist, 24 cm tall, with a push-pull cap; 775 g -->
<robot name="bottle">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.037" length="0.08"/></geometry>
      <material name="plastic_blue"><color rgba="0.15 0.35 0.75 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.033" length="0.03"/></geometry>
      <material name="plastic_blue"><color rgba="0.15 0.35 0.75 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.145" rpy="0 0 0"/>
      <geometry><cylinder radius="0.037" length="0.07"/></geometry>
      <material name="plastic_blue"><color rgba="0.15 0.35 0.75 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0898235" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.00234328" ixy="0" ixz="0" iyy="0.00234328" iyz="0" izz="0.000498963"/>
    </inertial>
  </link>
  <link name="cap">
    <visual>
      <origin xyz="0 0 0.195" rpy="0 0 0"/>
      <geometry><cylinder radius="0.029" length="0.03"/></geometry>
      <material name="cap_black"><color rgba="0.1 0.1 0.12 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.195" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="5.705e-06" ixy="0" ixz="0" iyy="5.705e-06" iyz="0" izz="8.41e-06"/>
    </inertial>
  </link>
  <link name="nozzle">
    <visual>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.011" length="0.03"/></geometry>
      <material name="nozzle_white"><color rgba="0.9 0.9 0.9 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="5.2625e-07" ixy="0" ixz="0" iyy="5.2625e-07" iyz="0" izz="3.025e-07"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_cap" type="fixed">
    <parent link="grasp_body"/>
    <child link="cap"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_body_to_nozzle" type="fixed">
    <parent link="grasp_body"/>
    <child link="nozzle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
