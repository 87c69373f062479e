# A small direction map for the tests of the report's explanation: the shipped map's
# points and limits on coarse grids (the eq. (16) map 13 x 24 directions, the simulated
# map 2 x 3), so that the full level runs in seconds.
eq16_grid: {latitudes: 13, longitudes: 24}
sim_grid: {latitudes: 2, longitudes: 3}
max_elevation_deg: 60
leading_tolerance_m: 0.002
match_tolerance: 0.05
points:
  - {name: tcp, point: tcp, note: "fingertip centre"}
  - {name: flange, point: flange, note: "flange centre"}
sim_point: tcp
