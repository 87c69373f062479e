<?xml version="1.0"?>
<!-- Test robot: a branched tree (a torso carrying two 2-link arms), for the sparse
     factorisation of M: dofs of one arm are not ancestors of the other's. -->
<robot name="branched_arms">
  <link name="base"/>
  <link name="torso">
    <inertial><origin xyz="0 0 0.2"/><mass value="5"/><inertia ixx="0.1" iyy="0.12" izz="0.05" ixy="0" ixz="0.01" iyz="0"/></inertial>
  </link>
  <joint name="waist" type="revolute"><parent link="base"/><child link="torso"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="100" velocity="2"/></joint>
  <link name="left_upper">
    <inertial><origin xyz="0.15 0 0" rpy="0.2 0 0"/><mass value="1.5"/><inertia ixx="0.002" iyy="0.02" izz="0.021" ixy="0.0003" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="left_shoulder" type="revolute"><parent link="torso"/><child link="left_upper"/><origin xyz="0 0.2 0.4" rpy="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/></joint>
  <link name="left_lower">
    <inertial><origin xyz="0.12 0 0"/><mass value="0.8"/><inertia ixx="0.001" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0.0001"/></inertial>
  </link>
  <joint name="left_elbow" type="revolute"><parent link="left_upper"/><child link="left_lower"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2"/></joint>
  <link name="right_upper">
    <inertial><origin xyz="0.15 0 0"/><mass value="1.6"/><inertia ixx="0.002" iyy="0.022" izz="0.02" ixy="0" ixz="0.0002" iyz="0"/></inertial>
  </link>
  <joint name="right_shoulder" type="revolute"><parent link="torso"/><child link="right_upper"/><origin xyz="0 -0.2 0.4" rpy="-0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/></joint>
  <link name="right_lower">
    <inertial><origin xyz="0.1 0.01 0"/><mass value="0.7"/><inertia ixx="0.001" iyy="0.009" izz="0.0095" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="right_slide" type="prismatic"><parent link="right_upper"/><child link="right_lower"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.1" effort="30" velocity="0.5"/></joint>
</robot>
