postures:
  q_min: [1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27]
  q_max: [1.06, -0.98, -0.78, -2.30, -2.08, 2.63, -1.70]
scenarios:
  I: {velocity_mps: 0.300}
  II: {velocity_mps: 0.150}
paper:
  - {scenario: I, configuration: q_min, force_N: 121.84, sd_N: 1.72}
  - {scenario: I, configuration: q_max, force_N: 149.05, sd_N: 6.49}
  - {scenario: II, configuration: q_min, force_N: 38.99, sd_N: 0.18}
  - {scenario: II, configuration: q_max, force_N: 56.17, sd_N: 1.28}
robot:
  hand: true
  armature_kgm2: 0.0
  tcp_offset_m: [0.0, 0.0, 0.1034]
  flange_link: panda_link8
strike:
  point: tcp
  direction: tool_z
  impactor_radius_m: 0.0125
rig:
  pendulum:
    length_m: 0.5
    arm_mass_kg: 0.30
    load_mass_kg: 1.0
    load_radius_m: 0.035
    sensor_mass_kg: 0.25
    sensor_thickness_m: 0.03
    sensor_radius_m: 0.035
  plate:
    mass_kg: 0.27
    side_m: 0.10
    thickness_m: 0.010
  cover:
    law: linear
    shore_a: 75
    hardness_relation: ruess
    thickness_m: 0.010
    density_kg_m3: 1200
    layer_correction: false
    modulus_scale: 1.0
    damping_s_per_m: 0.5
    free: [modulus_scale, damping_s_per_m]
    fitted_on: []
  sensor:
    rate_hz: 300
    filter_cutoff_hz: 150
    phase_s: 0.0
controller:
  stiffness_Nm_per_rad: [3000, 3000, 3000, 2500, 2500, 2000, 2000]
  damping_ratio: 1.0
  feedforward: true
  clamp_torque: true
approach:
  acceleration_time_s: 0.20
  cruise_time_s: 0.10
  after_contact_s: 0.06
simulation:
  timestep_s: 1.0e-4
  state_log_interval_s: 5.0e-4
  ik_step_m: 1.0e-4
perturb:
  velocity_rel: 0.01
  modulus_rel: 0.05
  damping_rel: 0.20
  pendulum_mass_rel: 0.02
  sensor_phase: true
