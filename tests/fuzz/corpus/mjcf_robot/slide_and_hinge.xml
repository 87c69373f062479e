<mujoco model="gantry">
  <compiler angle="radian" inertiafromgeom="auto"/>
  <default><geom rgba="0.5 0.5 0.5 1"/></default>
  <worldbody>
    <body name="carriage" pos="0 0 1">
      <joint name="x" type="slide" axis="1 0 0" range="-0.5 0.5" limited="true"/>
      <geom type="box" size="0.1 0.1 0.05" mass="3"/>
      <body name="arm" pos="0 0 -0.1" quat="0.7071067811865476 0 0.7071067811865476 0">
        <joint name="q" type="hinge" axis="0 1 0" armature="0.01"/>
        <geom type="cylinder" fromto="0 0 0 0.4 0 0" size="0.03"/>
        <body name="tool" pos="0.4 0 0"><geom type="sphere" size="0.04"/></body>
      </body>
    </body>
  </worldbody>
  <actuator><general joint="q" gear="50" forcelimited="true" forcerange="-2 2"/></actuator>
</mujoco>
