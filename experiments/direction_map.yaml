# `collide map` (sim/collide/direction_map.h): the q_max/q_min force ratio of Table I over
# the striking directions and points, first from eq. (16), then from the full replay. The
# experiment itself (postures, speeds, rig, cover, controller) comes from table1.yaml.
# Strict file: unknown keys, wrong types and out-of-range values are errors naming the key.
#
# Directions: latitude = elevation above the base x-y plane, longitude = azimuth from +x0
# about +z0 (base frame); our default direction +x0 is (0, 0).

# Fine grid of the eq. (16) map over the whole sphere: cell-centred latitudes (an odd count
# puts a row on the equator), longitudes -180 + j 360/n (an even count puts a column on
# +x0). 91 x 180 = 16,380 directions, 2 deg apart.
eq16_grid: {latitudes: 91, longitudes: 180}

# Coarse grid of the simulated map, over the band the rig can be struck in (|lat| <=
# max_elevation_deg), cell-centred in latitude: 9 x 24 = 216 directions (13.3 x 15 deg),
# each replayed at the four Table I rows = 864 replays. At least 2 x 2 (it is drawn as a
# heat map).
sim_grid: {latitudes: 9, longitudes: 24}

# The rig hangs the pendulum from a horizontal hinge; build_rig refuses directions within
# 60 deg of vertical (sim/collide/pendulum_rig.h), so the band cannot be wider than 60 deg.
max_elevation_deg: 60

# Leading-point check: a direction counts for a point only when no other part of the robot's
# collision geometry (URDF boxes/cylinders at the contact posture, in the plate's footprint)
# lies further along u than the point by more than this. 2 mm is about the cover's peak
# compression (~1.3 mm at 300 mm/s): a part leading by more would carry the contact alone.
leading_tolerance_m: 0.002

# A direction "reproduces" a measured q_max/q_min ratio when it is within this of the paper's
# (1.22 for I, 1.44 for II).
match_tolerance: 0.05

# Striking points (Robot::point specs: "tcp", "flange" or "LINK:x,y,z" with the offset in
# the URDF link's frame, m; hand geometry from models/panda/panda.urdf's collision boxes:
# hand box 0.06 x 0.2 x 0.058 m from z = 0 to 0.058 of panda_hand, fingers 0.02 x 0.015 x
# 0.045 m from z = 0.0584 to 0.1034). The eq. (16) map is drawn for each point.
points:
  - {name: tcp, point: tcp, note: "fingertip centre, flange + 0.1034 m along z: our default point"}
  - {name: fingertip_corner, point: "panda_leftfinger:0.01,0.015,0.045", note: "outer front corner of the left finger"}
  - {name: hand_side, point: "panda_hand:0,0.1,0.029", note: "centre of the hand housing's side face (+y of panda_hand)"}
  - {name: hand_front_edge, point: "panda_hand:0.03,0,0.058", note: "front edge of the hand housing, beside the fingers"}
  - {name: flange, point: flange, note: "flange centre (behind the hand when it is mounted)"}

# Name of the point of the simulated map (one of the points above).
sim_point: tcp
