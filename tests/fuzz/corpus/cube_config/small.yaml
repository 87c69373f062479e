grid_points: 1
q7_samples: 2
region: chest
velocity_mps: 0.5
