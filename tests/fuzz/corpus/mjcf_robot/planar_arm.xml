<?xml version="1.0"?>
<!-- a test arm -->
<mujoco model="planar">
  <compiler angle="degree" eulerseq="xyz"/>
  <default><joint type="hinge" axis="0 0 1" armature="0"/><default class="wide"><joint range="-170 170"/></default></default>
  <asset><mesh name="m" file="/nonexistent/link.stl"/></asset>
  <worldbody>
    <geom type="plane" size="1 1 0.1"/>
    <body name="link1">
      <joint name="j1" limited="false"/>
      <inertial pos="1 0 0" mass="1" diaginertia="1e-9 1e-9 1e-9"/>
      <geom type="capsule" fromto="0 0 0 1 0 0" size="0.02" mass="0"/>
      <geom type="mesh" mesh="m"/>
      <body name="link2" pos="1 0 0" euler="0 0 0">
        <joint name="j2" class="wide" limited="true"/>
        <inertial pos="0.5 0 0" mass="2" diaginertia="1e-9 1e-9 1e-9"/>
        <body name="tip" pos="0.5 0 0"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor joint="j1"/><motor joint="j2" gear="2" forcelimited="true" forcerange="-5 4"/></actuator>
</mujoco>
