<mujoco model="panda">
  <compiler angle="radian" inertiafromgeom="false" fusestatic="false" boundmass="0" boundinertia="0"/>
  <option timestep="0.001"/>
  <worldbody>
    <body name="panda_link0">
      <inertial pos="-0.041017999999999999 -0.00013999999999999999 0.049973999999999998" quat="-0.00078701149389160958 0.064553490259049981 0.0097032651111782185 0.99786676172446265" mass="0.62976900000000002" diaginertia="0.0031305107846664603 0.0038798390919025424 0.0043046501234309973"/>
      <geom name="panda_link0_geom0" type="cylinder" size="0.074999999999999997 0.070000000000000007" pos="-0.029999999999999999 0 0.070000000000000007" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
      <body name="panda_link1" pos="0 0 0.33300000000000002" quat="1 0 0 0">
        <joint name="panda_joint1" type="hinge" axis="0 0 1" limited="true" range="-2.8973 2.8973" armature="0" damping="0" frictionloss="0"/>
        <inertial pos="0.003875 0.002081 -0.047620000000000003" quat="0.51241293275316657 -0.49224657463339361 0.4938695384330562 0.50121769234226932" mass="4.9706840000000003" diaginertia="0.0085245562775430935 0.70343542923385638 0.70713701448860056"/>
        <geom name="panda_link1_geom0" type="cylinder" size="0.059999999999999998 0.10000000000000001" pos="0 0 -0.10000000000000001" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
        <body name="panda_link2" pos="0 0 0" quat="0.70710678118654757 -0.70710678118654746 0 0">
          <joint name="panda_joint2" type="hinge" axis="0 0 1" limited="true" range="-1.7627999999999999 1.7627999999999999" armature="0" damping="0" frictionloss="0"/>
          <inertial pos="-0.0031410000000000001 -0.028719999999999999 0.0034949999999999998" quat="0.95345790472118985 0.20580509425502785 0.21802836206834011 0.032029992774809855" mass="0.646926" diaginertia="0.0027342504979895148 0.028300106936833852 0.031032642565176634"/>
          <geom name="panda_link2_geom0" type="cylinder" size="0.059999999999999998 0.059999999999999998" pos="0 0 0" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
          <geom name="panda_link2_geom1" type="cylinder" size="0.059999999999999998 0.10000000000000001" pos="0 -0.10000000000000001 0" quat="0.70710678118654757 0.70710678118654746 0 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
          <body name="panda_link3" pos="0 -0.316 0" quat="0.70710678118654757 0.70710678118654746 0 0">
            <joint name="panda_joint3" type="hinge" axis="0 0 1" limited="true" range="-2.8973 2.8973" armature="0" damping="0" frictionloss="0"/>
            <inertial pos="0.027518000000000001 0.039252000000000002 -0.066502000000000006" quat="-0.49378178099676251 0.64687682862999885 0.50337486044499702 0.29041981889884899" mass="3.2286039999999998" diaginertia="0.0012463544407238243 0.0414792572706656 0.04150138828861058"/>
            <geom name="panda_link3_geom0" type="cylinder" size="0.059999999999999998 0.059999999999999998" pos="0 0 -0.059999999999999998" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
            <geom name="panda_link3_geom1" type="cylinder" size="0.055 0.041250000000000002" pos="0.041250000000000002 0 0" quat="0.70710678118654757 0 0.70710678118654746 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
            <body name="panda_link4" pos="0.082500000000000004 0 0" quat="0.70710678118654757 0.70710678118654746 0 0">
              <joint name="panda_joint4" type="hinge" axis="0 0 1" limited="true" range="-3.0718000000000001 -0.069800000000000001" armature="0" damping="0" frictionloss="0"/>
              <inertial pos="-0.053170000000000002 0.104419 0.027453999999999999" quat="0.0040275810074822411 0.52805582516622596 0.75330864432325484 -0.39200371233842196" mass="3.5878950000000001" diaginertia="0.010620083333833182 0.028148276242039763 0.034959640424127046"/>
              <geom name="panda_link4_geom0" type="cylinder" size="0.059999999999999998 0.065000000000000002" pos="0 0 0" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
              <geom name="panda_link4_geom1" type="cylinder" size="0.055 0.059999999999999998" pos="-0.082500000000000004 0.059999999999999998 0" quat="0.70710678118654757 -0.70710678118654746 0 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
              <geom name="panda_link4_geom2" type="cylinder" size="0.055 0.041250000000000002" pos="-0.041250000000000002 0 0" quat="0.70710678118654757 0 0.70710678118654746 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
              <body name="panda_link5" pos="-0.082500000000000004 0.38400000000000001 0" quat="0.70710678118654757 -0.70710678118654746 0 0">
                <joint name="panda_joint5" type="hinge" axis="0 0 1" limited="true" range="-2.8973 2.8973" armature="0" damping="0" frictionloss="0"/>
                <inertial pos="-0.011953 0.041064999999999997 -0.038436999999999999" quat="0.74899007921421379 -0.10835180238847331 -0.64728172535241069 -0.091104973424404656" mass="1.225946" diaginertia="0.0080343704726079934 0.028853091260661573 0.036762538266730427"/>
                <geom name="panda_link5_geom0" type="cylinder" size="0.050000000000000003 0.13" pos="0 0 -0.13" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
                <body name="panda_link6" pos="0 0 0" quat="0.70710678118654757 0.70710678118654746 0 0">
                  <joint name="panda_joint6" type="hinge" axis="0 0 1" limited="true" range="-0.017500000000000002 3.7524999999999999" armature="0" damping="0" frictionloss="0"/>
                  <inertial pos="0.060149000000000001 -0.014116999999999999 -0.010517" quat="0.05116107298261096 -0.14478662523995417 0.091781101746886487 0.98386767765031324" mass="1.666555" diaginertia="0.0015978650692349983 0.0043103737041972458 0.0058427612265677577"/>
                  <geom name="panda_link6_geom0" type="cylinder" size="0.050000000000000003 0.059999999999999998" pos="0 0 0" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
                  <geom name="panda_link6_geom1" type="cylinder" size="0.044999999999999998 0.043999999999999997" pos="0.043999999999999997 0 0" quat="0.70710678118654757 0 0.70710678118654746 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
                  <body name="panda_link7" pos="0.087999999999999995 0 0" quat="0.70710678118654757 0.70710678118654746 0 0">
                    <joint name="panda_joint7" type="hinge" axis="0 0 1" limited="true" range="-2.8973 2.8973" armature="0" damping="0" frictionloss="0"/>
                    <inertial pos="0.010517 -0.0042519999999999997 0.061596999999999999" quat="0.75398657508423561 -0.091860790197955955 -0.65024054920658148 0.015908110650689766" mass="0.73552200000000001" diaginertia="0.0045180299809193091 0.010105477144356221 0.01273449287472447"/>
                    <geom name="panda_link7_geom0" type="cylinder" size="0.044999999999999998 0.063500000000000001" pos="0 0 0.043499999999999997" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.90 0.90 0.88 1"/>
                    <body name="panda_link8" pos="0 0 0.107" quat="1 0 0 0">
                      <body name="panda_hand" pos="0 0 0" quat="0.92387953251128674 0 0 -0.38268343236508978">
                        <inertial pos="-0.01 0 0.029999999999999999" quat="0.70710678118654757 0.70710678118654746 -0 0" mass="0.72999999999999998" diaginertia="0.001 0.0016999999999999999 0.0025000000000000001"/>
                        <geom name="panda_hand_geom0" type="box" size="0.029999999999999999 0.10000000000000001 0.029000000000000001" pos="0 0 0.029000000000000001" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.30 0.30 0.32 1"/>
                        <body name="panda_leftfinger" pos="0 0 0.058400000000000001" quat="1 0 0 0">
                          <inertial pos="0 0 0" quat="0 0.70710678118654757 0 0.70710678118654746" mass="0.014999999999999999" diaginertia="7.5000000000000002e-07 2.3750000000000001e-06 2.3750000000000001e-06"/>
                          <geom name="panda_leftfinger_geom0" type="box" size="0.01 0.0074999999999999997 0.022499999999999999" pos="0 0.0074999999999999997 0.022499999999999999" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.30 0.30 0.32 1"/>
                        </body>
                        <body name="panda_rightfinger" pos="0 0 0.058400000000000001" quat="6.123233995736766e-17 0 0 1">
                          <inertial pos="0 0 0" quat="0 0.70710678118654757 0 0.70710678118654746" mass="0.014999999999999999" diaginertia="7.5000000000000002e-07 2.3750000000000001e-06 2.3750000000000001e-06"/>
                          <geom name="panda_rightfinger_geom0" type="box" size="0.01 0.0074999999999999997 0.022499999999999999" pos="0 0.0074999999999999997 0.022499999999999999" quat="1 0 0 0" contype="2" conaffinity="1" group="1" rgba="0.30 0.30 0.32 1"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="panda_joint1" forcelimited="true" forcerange="-87 87"/>
    <motor joint="panda_joint2" forcelimited="true" forcerange="-87 87"/>
    <motor joint="panda_joint3" forcelimited="true" forcerange="-87 87"/>
    <motor joint="panda_joint4" forcelimited="true" forcerange="-87 87"/>
    <motor joint="panda_joint5" forcelimited="true" forcerange="-12 12"/>
    <motor joint="panda_joint6" forcelimited="true" forcerange="-12 12"/>
    <motor joint="panda_joint7" forcelimited="true" forcerange="-12 12"/>
  </actuator>
</mujoco>
