? [side_m, grid_points]
: 3
