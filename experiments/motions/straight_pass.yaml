# A straight pass through the centre of the ISO 9283 reference cube (centre (0.515, 0, 0.226) m,
# side 0.4 m; paper Sec. V) along x0, from face to face, the tool pointing down (flange z along
# -z0, hand frame along +x0: the cube sweep's tool orientation, experiments/cube.yaml).
name: straight_pass
description: straight pass through the cube's centre along x0, tool down
limits: panda_limits.yaml
orientation: fixed
waypoints:
  - {position_m: [0.315, 0.0, 0.226], tool_down_yaw_rad: 0.7853981633974483}
  - {position_m: [0.715, 0.0, 0.226]}
regions: all          # the strictest region at each sample of those permitting transient contact
points: [tcp]
mass: directional     # m_u along the TCP's direction of motion
human_speed_mps: 0.0  # ISO/TS 15066 relative speed: the human's speed added to the robot's (0: a person at rest)
samples: 1000
