# The paper's validation experiment (Table I) for `collide`, and the postures `mrm
# --posture` reads. Every parameter the paper does not state is explicit here, with the
# reason for its default. Strict file: unknown keys, wrong types and missing keys are
# errors naming the key. Units: SI (m, kg, s, N, rad).

# Null-space configurations of the Panda for one task point (paper Sec. V), rad.
postures:
  q_min: [1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27]
  q_max: [1.06, -0.98, -0.78, -2.30, -2.08, 2.63, -1.70]

# Collision speed of the robot (paper Table I).
scenarios:
  I: {velocity_mps: 0.300}
  II: {velocity_mps: 0.150}

# Measured peak forces, mean +- sd of 3 repetitions (paper Table I, 300 Hz F/T sensor).
# mrm_kg (optional key): the paper's own MRM of the posture, quoted from its Sec. V (the
# collision experiment): "The MRM at the point of collision is 1.38 kg and 2.75 kg for q_min
# and q_max, respectively" - the paper's model and point (not named there), not ours; shown
# next to ours in every table and never used to compute or tune anything. The paper's text
# reads the forces as "approximately 20 % in (I) and 30 % in (II)" lower at q_min.
paper:
  - {scenario: I, configuration: q_min, force_N: 121.84, sd_N: 1.72, mrm_kg: 1.38}
  - {scenario: I, configuration: q_max, force_N: 149.05, sd_N: 6.49, mrm_kg: 2.75}
  - {scenario: II, configuration: q_min, force_N: 38.99, sd_N: 0.18, mrm_kg: 1.38}
  - {scenario: II, configuration: q_max, force_N: 56.17, sd_N: 1.28, mrm_kg: 2.75}

# The robot model (models/panda/panda.urdf, Gaz et al. 2019 dynamics). The paper's robot
# carries the Franka Hand; no rotor inertia (armature) as in Gaz et al. (Menagerie: 0.1).
robot:
  hand: true
  armature_kgm2: 0.0
  tcp_offset_m: [0.0, 0.0, 0.1034]   # franka_description hand_tcp
  flange_link: panda_link8

# What strikes the plate (not stated in the paper).
strike:
  # the TCP (fingertip centre, flange + 0.1034 m): the point the paper's MRM refers to
  # as "end effector", and the front-most point of the hand when moving along the tool axis
  point: tcp
  # tool_z: the flange z axis at the contact posture, which at q_min/q_max points along
  # +x0 (forward kinematics of the DH table): the robot moves "forward" along its tool, as in a push.
  direction: tool_z
  # a rigid sphere whose front point is the striking point; 12.5 mm is the spherical
  # impactor of the paper's safety-curve example (Haddadin et al. 2012)
  impactor_radius_m: 0.0125
  # Optional: the spheres of the hand that strike instead of the impactor (fingertips, hand
  # body), each {name, centre_m (in the striking point's link frame, here the flange
  # frame), radius_m} applying the cover law with its own radius; the pendulum is placed
  # so that the front-most sphere touches at the contact posture. Absent or []: the single
  # impactor above (today). A plausible closed-gripper pair (not used): the finger pads
  # 8 mm either side of the TCP along the hand y axis (hand = flange rotated -45 deg
  # about z), radius ~8 mm (the pads' rounded edges):
  #   - {name: finger_left,  centre_m: [0.0057, 0.0057, 0.0954], radius_m: 0.008}
  #   - {name: finger_right, centre_m: [-0.0057, -0.0057, 0.0954], radius_m: 0.008}
  # range: radius 0.005-0.03 m (finger pad edge to hand body); centres on the hand
  primitives: []

rig:
  # Free pendulum of the CSM device (Kirschner et al., ICRA 2021); geometry not published.
  pendulum:
    length_m: 0.5            # pivot to plate centre: a bench-top device of ~0.5 m
    arm_mass_kg: 0.30        # aluminium tube ~20 mm, 0.5 m
    load_mass_kg: 1.0        # the paper's "1 kg additional load" (known)
    load_radius_m: 0.035     # steel sphere-equivalent of 1 kg (r = 31 mm) plus clamp
    sensor_mass_kg: 0.25     # a small 6-DoF F/T sensor with adapter plates (ATI Mini45: 0.09 kg + adapters)
    sensor_thickness_m: 0.03
    sensor_radius_m: 0.035
  plate:
    mass_kg: 0.27            # aluminium 100 x 100 x 10 mm (2700 kg/m^3)
    side_m: 0.10
    thickness_m: 0.010
  cover:
    # Hertz contact of the rigid spherical impactor on a bonded, incompressible layer with
    # the Dimitriadis (2002) thin-layer correction (sim/collide/cover_law.h): physical
    # units, stiffening with compression, independent of what strikes it.
    law: hertz_layer
    shore_a: 75              # paper
    hardness_relation: gent  # Gent (1958): 7.05 MPa at 75 ShA (Qi 2003: 6.5, Ruess: 13.3)
    thickness_m: 0.010       # unknown; a common sheet thickness of damping covers
    density_kg_m3: 1200      # rubber
    layer_correction: true
    modulus_scale: 1.0       # 1 = the hardness relation as published (not fitted)
    # Hunt-Crossley alpha: restitution e ~ 1 - (2/3) alpha v, so 0.5 s/m gives e ~ 0.9 at
    # 0.3 m/s: a lightly damped 75 ShA compound (rebound resilience of NBR/PU 30-60 %
    # is measured at higher speeds); deliberately mild, see README
    damping_s_per_m: 0.5
    free: [modulus_scale]    # what `collide calibrate` may fit
    fitted_on: []            # rows these values were fitted on: none (the prior)
  # Emulated F/T sensor: the paper reads it at 300 Hz.
  sensor:
    rate_hz: 300
    filter_cutoff_hz: 150    # 2nd-order Butterworth anti-alias at the output Nyquist frequency
    phase_s: 0.0             # first sample time modulo 1/300 s; --perturb draws it

# Joint impedance with gravity compensation and feed-forward (gains: libfranka examples_common.cpp).
controller:
  stiffness_Nm_per_rad: [3000, 3000, 3000, 2500, 2500, 2000, 2000]  # libfranka setDefaultBehavior
  damping_ratio: 1.0         # D_i = 2 zeta sqrt(K_i M_ii(q_contact)); libfranka's damping is not published
  feedforward: true          # M qdd_d + c + g from the model
  clamp_torque: true         # URDF effort limits (87 / 12 Nm)

# The physics of a real Panda beyond the rigid, per-step-controlled model. Every default
# below keeps today's rigid replay (all off); the values are the ones an option takes when
# switched on, each with its range for `collide sensitivity` / `calibrate`. Optional
# section: absent means all off.
robot_physics:
  # Elastic joints (harmonic drive + joint torque sensor in series): per joint a rotor of
  # inertia J_m (reflected to the link side, N^2 I_rotor) behind a torsional spring K with
  # damping D; the controller acts on the rotor (motor-side position feedback, spring
  # deflection feed-forward). K -> inf gives the rigid robot with armature J_m.
  joint_elasticity:
    enabled: false
    # range: 3e3-1e5 Nm/rad. Not published for the Panda. Harmonic Drive's CSF/CSG
    # catalogue lists the gears' torsional stiffness (sizes 14-25, "Torsional Stiffness"
    # section) in the 1e4-1e5 Nm/rad class; a strain-gauge torque sensor in series lowers
    # the joint's, so 1e4 is the middle of the range, not a measurement.
    stiffness_Nm_per_rad: [1.0e4, 1.0e4, 1.0e4, 1.0e4, 1.0e4, 1.0e4, 1.0e4]
    # range: 0-50 Nms/rad: structural damping of the gear (unknown; 0 is the conservative
    # end: the collocated controller damps the rotor)
    damping_Nms_per_rad: [0, 0, 0, 0, 0, 0, 0]
    # range: 0.01-0.61 kg m^2 per joint. Values: the reflected motor inertias Franka gives
    # for the FR3 (RobotLocomotion/drake manipulation/models/franka_description/README.md:
    # 0.606 A1-A2, 0.462 A3-A4, 0.206 A5-A7); the Panda's are not published; Menagerie
    # uses 0.1 on every joint.
    rotor_inertia_kgm2: [0.606, 0.606, 0.462, 0.462, 0.206, 0.206, 0.206]
  control_loop:
    # 0: the controller is evaluated every physics step (today). The Panda's FCI runs at
    # 1 kHz (libfranka kDeltaT = 1 ms) with the torque held between cycles. range: 0 or
    # 500-1e4 Hz (and at most 1 / simulation.timestep_s)
    rate_hz: 0
    # 0: none. libfranka include/franka/rate_limiting.h kMaxTorqueRate = 1000 Nm/s per
    # joint (applied by limitRate to commanded torques). range: 0 or 100-1e4 Nm/s
    torque_rate_limit_Nm_per_s: 0
  # Collision reflex: when the external torque of a joint (J^T f) or the external force
  # at the robot exceeds its threshold, the robot stops and holds where it is (reference
  # frozen at the measured posture, zero velocity). Checked once per control cycle.
  reflex:
    enabled: false
    # libfranka examples_common.cpp setDefaultBehavior upper thresholds: 20 Nm, 20 N.
    # range: 5-100 Nm, 5-100 N (setCollisionBehavior accepts any; 20 is the examples')
    joint_torque_threshold_Nm: [20, 20, 20, 20, 20, 20, 20]
    force_threshold_N: 20

# Straight Cartesian approach along the direction of motion.
approach:
  acceleration_time_s: 0.20  # minimum-jerk speed ramp 0 -> v_r, done 0.1 s before contact
  cruise_time_s: 0.10        # constant speed: ~10 impedance time constants for transients to die out
  after_contact_s: 0.06      # contact lasts ~10-20 ms; the commanded path continues into the plate

simulation:
  timestep_s: 1.0e-4         # contact period ~20 ms: 200 steps per contact; halving it changes peaks < 1 % (test)
  state_log_interval_s: 5.0e-4  # state snapshots for rendering (every step near contact)
  ik_step_m: 1.0e-4          # RK4 step of the approach's differential IK

# Ranges of --perturb (uniform, relative +- around the value above).
perturb:
  velocity_rel: 0.01         # the robot's speed accuracy (checked to 1 % at contact)
  modulus_rel: 0.05          # batch scatter of the cover's hardness (+- 2 ShA ~ +- 5 % E)
  damping_rel: 0.20
  pendulum_mass_rel: 0.02    # arm, sensor and plate masses (the 1 kg load is known)
  sensor_phase: true         # where the 300 Hz samples fall relative to the peak

# What the paper does not state: the range each unknown may plausibly take, and why.
# `collide sensitivity` varies these over their ranges; `collide calibrate --free NAME,...`
# fits any subset (bounded to these ranges) on named rows and reports the held-out rows.
# Every parameter of the registry (sim/collide/unknowns.h) must be listed; the values
# above are the nominal ones and must lie inside. scale: linear | log (sampled in log
# space) | boolean (a switch, 0 = false). Relative parameters (*_scale) multiply the values
# above (nominal 1).
unknowns:
  free: []                   # what `collide calibrate --global` fits: nothing (the prior is fitted on nothing)
  # Candidate explanations that `collide --explain full` fits, each leave-one-row-out (a fit
  # on three rows, judged on the fourth): one per group of unknowns that could make the
  # postures differ - where and with what the robot struck, the struck mass, the cover's
  # law, the robot's own joints and controller. Fitting is a search for an explanation, not
  # a calibration of the prior: the prior above stays fitted on nothing.
  candidates:
    direction: [strike.azimuth_deg, strike.elevation_deg]
    striking_point: [strike.tcp_offset_z_m, strike.impactor_radius_m]
    struck_mass: [pendulum.length_m, pendulum.sensor_mass_kg, plate.mass_kg]
    cover: [cover.modulus_scale, cover.thickness_m, cover.damping_s_per_m]
    controller: [controller.stiffness_scale, controller.damping_ratio, robot.armature_kgm2]
    sensor: [sensor.filter_cutoff_hz, sensor.phase_fraction]
  ranges:
    strike.azimuth_deg: {low: -30, high: 30, scale: linear, source: "direction of motion about z0 from +x0 (the tool axis at both postures); the paper states none; +-30 deg spans a hand-aligned plate and the direction of the largest m_u ratio between the postures (~24 deg)"}
    strike.elevation_deg: {low: -20, high: 20, scale: linear, source: "direction above/below the x0-y0 plane; the paper states none; a pendulum struck far off horizontal swings up out of the plate"}
    strike.tcp_offset_z_m: {low: 0.09, high: 0.115, scale: linear, source: "striking point on the tool axis, about the fingertip centre (0.1034 m, franka_description hand_tcp); below ~0.085 m the fingers and hand reach the pendulum first (the replay reports no cover contact)"}
    strike.impactor_radius_m: {low: 0.005, high: 0.05, scale: log, source: "radius of the striking surface: a fingertip edge (~5 mm) to a flat face of the hand (~50 mm); 12.5 mm is the paper's safety-curve impactor (Haddadin et al. 2012)"}
    pendulum.length_m: {low: 0.3, high: 1.0, scale: linear, source: "pivot to plate centre of the CSM device (Kirschner et al. 2021), geometry not published: bench-top devices of 0.3-1 m"}
    pendulum.arm_mass_kg: {low: 0.1, high: 1.0, scale: log, source: "arm of the pendulum: a light aluminium tube (0.1 kg) to a steel bar (1 kg); not published"}
    pendulum.sensor_mass_kg: {low: 0.1, high: 0.6, scale: linear, source: "6-DoF F/T sensor with adapter plates: ATI Mini45 (0.09 kg) to Gamma-class sensors (~0.3 kg) plus adapters; not published"}
    plate.mass_kg: {low: 0.1, high: 0.8, scale: linear, source: "collision plate 100 x 100 mm: aluminium 4 mm (0.11 kg) to steel 10 mm (0.79 kg); not published"}
    cover.modulus_scale: {low: 0.92, high: 1.89, scale: log, source: "Young's modulus of 75 ShA over Gent's 7.05 MPa: Qi et al. 2003 (6.5 MPa) to Ruess / BS 903 (13.3 MPa)"}
    cover.thickness_m: {low: 0.003, high: 0.02, scale: log, source: "cover thickness: common damping-cover sheets of 3-20 mm; not published"}
    cover.damping_s_per_m: {low: 0.0, high: 2.0, scale: linear, source: "Hunt-Crossley alpha, restitution e ~ 1 - (2/3) alpha v: elastic (0) to e ~ 0.6 at 0.3 m/s (rebound resilience of 75 ShA compounds 30-60 %)"}
    cover.layer_correction: {low: 0, high: 1, scale: boolean, source: "bonded thin-layer stiffening (Dimitriadis et al. 2002) on, or plain Hertz (a thick or unbonded cover)"}
    controller.stiffness_scale: {low: 0.1, high: 1.5, scale: log, source: "factor on the joint stiffness above: the experiment's gains are not published; user-set joint impedances are often well below libfranka's default behaviour"}
    controller.damping_ratio: {low: 0.3, high: 1.5, scale: linear, source: "joint damping ratio; libfranka's internal damping is not published"}
    controller.feedforward: {low: 0, high: 1, scale: boolean, source: "model feed-forward M qdd_d + c + g on, or gravity compensation and impedance only"}
    robot.armature_kgm2: {low: 0.0, high: 0.1, scale: linear, source: "rotor inertia per joint: none identified by Gaz et al. 2019 (0) to MuJoCo Menagerie's Panda (0.1)"}
    sensor.filter_cutoff_hz: {low: 30, high: 1000, scale: log, source: "anti-alias filter of the F/T sensor's 300 Hz output: configurable in the sensor's firmware; the paper states none"}
    sensor.phase_fraction: {low: 0.0, high: 0.99, scale: linear, source: "where the 300 Hz samples fall relative to the contact, as a fraction of the period (phase_s x rate_hz)"}
    scenarios.velocity_scale: {low: 0.98, high: 1.02, scale: linear, source: "factor on the collision speeds: the robot's speed accuracy (checked to 1 % at contact)"}
    robot_physics.joint_elasticity: {low: 0, high: 1, scale: boolean, source: "rigid joints (0) or harmonic drives with joint torque sensors in series (1): the Panda has both (its tau_J sensors are read by libfranka); their stiffness is not published"}
    robot_physics.joint_stiffness_scale: {low: 0.3, high: 10, scale: log, source: "factor on robot_physics.joint_elasticity.stiffness_Nm_per_rad (1e4): 3e3-1e5 Nm/rad, the Harmonic Drive CSF/CSG torsional-stiffness class lowered by the torque sensor in series (see that section); acts only with joint_elasticity 1"}
    robot_physics.rotor_inertia_scale: {low: 0.05, high: 1, scale: log, source: "factor on robot_physics.joint_elasticity.rotor_inertia_kgm2 (the FR3's reflected motor inertias 0.206-0.606 kg m^2): 0.01-0.03 kg m^2 at 0.05 (small motors) to the FR3's values; the Panda's are not published; acts only with joint_elasticity 1"}
    robot_physics.control_loop_1khz: {low: 0, high: 1, scale: boolean, source: "controller evaluated every physics step (0) or at the FCI's 1 kHz with the torque held between cycles (1; libfranka kDeltaT = 1 ms)"}
    robot_physics.torque_rate_limit: {low: 0, high: 1, scale: boolean, source: "no bound (0) or libfranka's limitRate bound on commanded torques, kMaxTorqueRate = 1000 Nm/s per joint (1; include/franka/rate_limiting.h)"}
    robot_physics.reflex: {low: 0, high: 1, scale: boolean, source: "no collision reaction (0) or stop and hold at the thresholds of robot_physics.reflex (1; libfranka setCollisionBehavior); whether the paper's runs triggered it is not stated"}
    robot_physics.reflex_threshold_scale: {low: 0.25, high: 5, scale: log, source: "factor on the reflex thresholds (20 Nm, 20 N: libfranka examples_common.cpp setDefaultBehavior): 5-100 Nm and N; acts only with reflex 1"}
