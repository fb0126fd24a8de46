<robot name="parts">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/></inertial>
    <visual><origin xyz="0 0 0.05" rpy="0 0 1.57"/><geometry><box size="0.1 0.2 0.1"/></geometry>
      <material name="grey"/></visual>
    <visual><geometry><cylinder radius="0.03" length="0.2"/></geometry></visual>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="hand">
    <visual><geometry><mesh filename="package://icub/meshes/hand.stl" scale="0.001 0.001 0.001"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/hand.obj"/></geometry></collision>
  </link>
  <joint name="r_hand_index_1_joint" type="revolute"><parent link="base"/><child link="hand"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="2"/></joint>
</robot>
