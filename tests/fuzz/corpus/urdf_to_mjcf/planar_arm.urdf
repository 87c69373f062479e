<?xml version="1.0"?>
<!-- Test robot: a planar two-link arm (hinges about z), 1 m links with 1 kg point-like
     masses at the link ends. Its tip can only move in the x-y plane: Lambda_v_inv has rank
     2, a translational singularity in every posture. Hand-computable: with q = (0, pi/2),
     M = [[1 + 2 + 2*cos q2... see urdf_to_mjcf_test.cc]] -->
<robot name="planar_arm">
  <link name="base"/>
  <link name="link1">
    <inertial><origin xyz="1 0 0"/><mass value="1"/><inertia ixx="1e-9" iyy="1e-9" izz="1e-9" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.02" length="1"/></geometry></visual>
  </link>
  <link name="link2">
    <inertial><origin xyz="1 0 0"/><mass value="1"/><inertia ixx="1e-9" iyy="1e-9" izz="1e-9" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/><geometry><box size="0.04 0.04 1"/></geometry></collision>
  </link>
  <joint name="j1" type="continuous"><parent link="base"/><child link="link1"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="1 0 0"/><axis xyz="0 0 2"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
</robot>
