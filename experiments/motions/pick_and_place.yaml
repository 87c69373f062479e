# A pick-and-place across the ISO 9283 reference cube: lift from a pick point near one
# corner of its lower layer, carry diagonally across the cube at its upper layer, turning
# the part by a quarter turn about the tool axis on the way, and set it down near the
# opposite corner. The two upper corners are rounded (5 cm blends), so the arm does not stop
# there; it stops at the pick and the place point.
name: pick_and_place
description: pick near one lower corner of the cube, carry across at the top, place near the opposite corner
limits: panda_limits.yaml
orientation: fixed
blend_m: 0.05
waypoints:
  - {position_m: [0.415, -0.15, 0.076], tool_down_yaw_rad: 0.7853981633974483}
  - {position_m: [0.415, -0.15, 0.326]}
  - {position_m: [0.615, 0.15, 0.326], tool_down_yaw_rad: 2.356194490192345}
  - {position_m: [0.615, 0.15, 0.076]}
regions: all
points: [tcp]
mass: directional
human_speed_mps: 0.0
samples: 1000
