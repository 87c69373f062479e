# Joint limits of the Franka Emika Panda for the motion planner (sim/motion), with sources.
# The planner refuses limits wider than the robot file's (models/panda/panda.urdf carries the
# same position and velocity limits); effort limits are the URDF's (87 Nm joints 1-4, 12 Nm
# joints 5-7), used by the executing controller's torque clamp.
joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
position_rad:
  lower: [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
  upper: [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
  source: "frankaemika/franka_ros @ c11f000c, franka_description/robots/panda/joint_limits.yaml"
velocity_rad_s:
  values: [2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100]
  source: "frankaemika/franka_ros @ c11f000c, franka_description/robots/panda/joint_limits.yaml"
acceleration_rad_s2:
  values: [15, 7.5, 10, 12.5, 15, 20, 20]
  source: "libfranka's published limits of the Panda (FCI documentation, Robot and interface specifications; libfranka @ 155ddac8 kMaxJointAcceleration)"
