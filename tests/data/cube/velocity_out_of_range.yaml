velocity_mps: 1e9
