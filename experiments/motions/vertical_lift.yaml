# A vertical lift through the centre of the ISO 9283 reference cube, from its bottom face
# (2.6 cm above the mounting plane) to its top, tool down as in the cube sweep.
name: vertical_lift
description: vertical lift through the cube's centre along z0, tool down
limits: panda_limits.yaml
orientation: fixed
waypoints:
  - {position_m: [0.515, 0.0, 0.026], tool_down_yaw_rad: 0.7853981633974483}
  - {position_m: [0.515, 0.0, 0.426]}
regions: all
points: [tcp]
mass: directional
human_speed_mps: 0.0
samples: 1000
