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
paper:
  - {scenario: I, configuration: q_min, force_N: 121.84, sd_N: 1.72}
  - {scenario: I, configuration: q_max, force_N: 149.05, sd_N: 6.49}
  - {scenario: II, configuration: q_min, force_N: 38.99, sd_N: 0.18}
  - {scenario: II, configuration: q_max, force_N: 56.17, sd_N: 1.28}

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
