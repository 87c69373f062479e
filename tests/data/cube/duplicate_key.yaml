side_m: 0.4
grid_points: 3
side_m: 0.2
