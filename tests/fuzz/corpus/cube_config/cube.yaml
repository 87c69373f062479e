# Workspace study (paper Figs. 6 and 7): `cube sweep` reads this file. Every key is
# optional (defaults in sim/workspace/cube_config.h); unknown keys are rejected.
centre_m: [0.515, 0.0, 0.226]   # ISO 9283 reference cube of the Panda, base frame [m]
side_m: 0.4                     # edge length [m]
grid_points: 9                  # points per axis: 9 x 9 x 9 = 729
# flange frame Rx(pi) Rz(tool_yaw_rad): tool (flange z) along -z0, pointing down; pi/4
# aligns the hand with the base x axis as at the Panda's ready posture
tool_yaw_rad: 0.7853981633974483
q7_samples: 72                  # self-motion samples per point (q7 grid over its range)
point: tcp                      # point of interest for MRM, GIM and the force
region: paper_head              # M_H 4.5 kg, K_H 1000 N/mm; or an ISO/TS 15066 key
velocity_mps: 1.0               # relative speed in eq. (16) [m/s]
force_rel_tol: 1.0e-8           # quadrature tolerance of the mean collision force
radial_bin_m: 0.025             # bin width of the averages over the radial distance [m]
