grid_points: 2.5
