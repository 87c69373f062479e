centre_m: [0, 0, 0]
side_m: 0
tool_yaw_rad: -3.14
point: flange
radial_bin_m: 1e-3
force_rel_tol: 1e-4
