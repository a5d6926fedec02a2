<!-- bottle: a 250 ml juice bottle standing, 6.5 cm across, 13.5 cm tall, with a label and a wide cap; 406 g -->
<robot name="bottle">
  <link name="grasp_body">
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.09"/></geometry>
      <material name="glass_clear"><color rgba="0.8 0.75 0.55 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.0975" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.015"/></geometry>
      <material name="glass_clear"><color rgba="0.8 0.75 0.55 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.017" length="0.01"/></geometry>
      <material name="glass_clear"><color rgba="0.8 0.75 0.55 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.0515122" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000464624" ixy="0" ixz="0" iyy="0.000464624" iyz="0" izz="0.000193567"/>
    </inertial>
  </link>
  <link name="label">
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0325" length="0.05"/></geometry>
      <material name="label_orange"><color rgba="0.95 0.55 0.1 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="0.002"/>
      <inertia ixx="9.44792e-07" ixy="0" ixz="0" iyy="9.44792e-07" iyz="0" izz="1.05625e-06"/>
    </inertial>
  </link>
  <link name="cap">
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.019" length="0.02"/></geometry>
      <material name="cap_green"><color rgba="0.2 0.55 0.2 1"/></material>
    </visual>
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="0.004"/>
      <inertia ixx="4.94333e-07" ixy="0" ixz="0" iyy="4.94333e-07" iyz="0" izz="7.22e-07"/>
    </inertial>
  </link>
  <joint name="grasp_body_to_label" type="fixed">
    <parent link="grasp_body"/>
    <child link="label"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="grasp_body_to_cap" type="fixed">
    <parent link="grasp_body"/>
    <child link="cap"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
