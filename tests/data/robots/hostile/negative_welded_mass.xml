<mujoco model="two_link">
  <!-- a two-link arm with a welded hand; each file of this folder is wrong in one way -->
  <compiler angle="radian" autolimits="true"/>
  <default>
    <joint axis="0 0 1" armature="0.1"/>
  </default>
  <worldbody>
    <body name="l1" pos="0 0 0.1">
      <joint name="j1" range="-2 2"/>
      <inertial pos="0.2 0 0" mass="2" diaginertia="0.01 0.02 0.02"/>
      <body name="l2" pos="0.4 0 0">
        <joint name="j2" range="-2.5 2.5"/>
        <inertial pos="0.15 0 0" mass="1" fullinertia="0.002 0.003 0.0031 0.0004 0 0.0001"/>
        <body name="hand" pos="0.3 0 0">
          <inertial pos="0.03 0 0" mass="-0.73" diaginertia="0.001 0.0025 0.0017"/>
          <site name="tip" pos="0.1 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
