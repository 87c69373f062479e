<mujoco model="styled">
  <compiler angle="radian" meshdir="assets"/>
  <option integrator="implicitfast"/>
  <default>
    <default class="arm">
      <joint axis="0 0 1" armature="0.1" damping="2" frictionloss="0.5" actuatorfrcrange="-40 40"/>
      <position kp="100" kv="10" inheritrange="1"/>
      <general forcerange="-30 30"/>
      <geom group="3" contype="1"/>
      <site size="0.01" rgba="1 0 0 1"/>
    </default>
  </default>
  <asset><mesh name="base" file="base.stl"/></asset>
  <worldbody>
    <light pos="0 0 2"/>
    <body name="base" childclass="arm">
      <geom type="mesh" mesh="base"/>
      <body name="l1" pos="0 0 0.1">
        <joint name="j1" range="-2 2"/>
        <inertial pos="0.2 0 0" mass="2" diaginertia="0.01 0.02 0.02"/>
        <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.03"/>
        <body name="l2" pos="0.4 0 0">
          <joint name="j2" range="-2.5 2.5" actuatorfrcrange="-10 10"/>
          <inertial pos="0.15 0 0" mass="1" fullinertia="0.002 0.003 0.0031 0.0004 0 0.0001"/>
          <camera name="c" pos="0 0 0.1" resolution="640 480"/>
          <site name="tool" pos="0.3 0 0" quat="1 0 1 0"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position class="arm" joint="j1"/>
    <position class="arm" joint="j2" forcerange="-50 50"/>
  </actuator>
</mujoco>
