<mujoco model="off_origin">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="a" pos="0.1 0 0.2" quat="0.9 0.1 0.2 0.3">
      <joint name="h1" axis="0 1 1" pos="0.05 -0.02 0.1" ref="0.4" range="-2 2"/>
      <inertial pos="0.2 0.01 0" mass="1.5" diaginertia="0.01 0.02 0.025"/>
      <body name="b" pos="0.4 0 0" euler="0.3 0.2 0.1">
        <joint name="s" type="slide" axis="1 0.5 0" pos="0.3 0 0" ref="0.01" range="-0.1 0.2"/>
        <joint name="h2" axis="0 0 1" pos="0 0.03 0"/>
        <inertial pos="0.1 0 0.02" mass="0.8" diaginertia="0.004 0.005 0.006"/>
        <site name="tip" pos="0.3 0.02 0" quat="0 1 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
