<?xml version="1.0"?>
<!-- Test robot for the dynamics form (welded links merged): fixed joints with offsets and
     rotations before, between and after the moving joints, massive welded links with
     rotated inertial frames and off-diagonal inertia, and a prismatic joint. Arbitrary
     numbers; what matters is that both MJCF forms describe the same rigid bodies. -->
<robot name="welded_arm">
  <link name="base">
    <inertial><origin xyz="0.01 0 0.02"/><mass value="3"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="mount">
    <inertial><origin xyz="0 0.02 0.01" rpy="0.1 0.2 0.3"/><mass value="0.5"/><inertia ixx="0.002" iyy="0.003" izz="0.004" ixy="0.0001" ixz="0" iyz="0.0002"/></inertial>
  </link>
  <joint name="base_to_mount" type="fixed"><parent link="base"/><child link="mount"/><origin xyz="0.05 -0.02 0.1" rpy="0.3 -0.2 0.5"/></joint>
  <link name="upper">
    <inertial><origin xyz="0.15 0.01 -0.02" rpy="0.4 0 -0.3"/><mass value="2.0"/><inertia ixx="0.004" iyy="0.03" izz="0.031" ixy="0.001" ixz="-0.0005" iyz="0.0003"/></inertial>
    <collision><origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.04" length="0.3"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute"><parent link="mount"/><child link="upper"/><origin xyz="0 0 0.08" rpy="0 0.4 0.1"/><axis xyz="0 1 0.2"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/></joint>
  <link name="bracket">
    <inertial><origin xyz="0.01 0.03 0" rpy="-0.7 0.2 1.1"/><mass value="0.8"/><inertia ixx="0.001" iyy="0.002" izz="0.0025" ixy="-0.0002" ixz="0.0001" iyz="0"/></inertial>
  </link>
  <joint name="upper_to_bracket" type="fixed"><parent link="upper"/><child link="bracket"/><origin xyz="0.3 0 0.02" rpy="0.2 0.1 -0.4"/></joint>
  <link name="empty_adapter"/>
  <joint name="bracket_to_adapter" type="fixed"><parent link="bracket"/><child link="empty_adapter"/><origin xyz="0 0.02 0.03" rpy="1.5707963267948966 0 0"/></joint>
  <link name="slider">
    <inertial><origin xyz="0 0 0.05"/><mass value="1.2"/><inertia ixx="0.005" iyy="0.005" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="extend" type="prismatic"><parent link="empty_adapter"/><child link="slider"/><origin xyz="0.01 0 0" rpy="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.2" effort="100" velocity="0.5"/></joint>
  <link name="forearm">
    <inertial><origin xyz="0.1 0 0" rpy="0 0.3 0"/><mass value="1.0"/><inertia ixx="0.001" iyy="0.01" izz="0.0105" ixy="0" ixz="0.0002" iyz="0"/></inertial>
  </link>
  <joint name="elbow" type="revolute"><parent link="slider"/><child link="forearm"/><origin xyz="0 0.02 0.1" rpy="-0.3 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2"/></joint>
  <link name="tool">
    <inertial><origin xyz="0 0 0.03" rpy="0.5 0.5 0.5"/><mass value="0.4"/><inertia ixx="0.0004" iyy="0.0005" izz="0.0003" ixy="0.00001" ixz="0" iyz="0.00002"/></inertial>
  </link>
  <joint name="forearm_to_tool" type="fixed"><parent link="forearm"/><child link="tool"/><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/></joint>
  <link name="tip"/>
  <joint name="tool_to_tip" type="fixed"><parent link="tool"/><child link="tip"/><origin xyz="0 0.01 0.06" rpy="0.2 0 0"/></joint>
</robot>
