# Metrics core: reflected mass, MRM, GIM, forces (metrics/, Eigen only) and the robot
# model behind a thin MuJoCo adapter (robot/). No simulation loop, rig or output format.

add_library(mrms_metrics STATIC
  common/errors.cc
  common/parse.cc
  common/utf8.cc
  common/text_file.cc
  common/staged_output.cc
  common/xml_escape.cc
  common/number_format.cc
  metrics/carlson.cc
  metrics/quadrature.cc
  metrics/reflected_mass.cc
  metrics/collision_force.cc
  metrics/iso15066.cc
  metrics/chain_dynamics.cc
  metrics/symmetric_eigen3.cc
  metrics/brent.cc
  metrics/mass_properties.cc
)
target_include_directories(mrms_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_metrics PUBLIC Eigen3::Eigen mrms_options)

add_library(mrms_robot STATIC
  robot/mujoco_adapter.cc
  robot/mjcf_element.cc
  robot/urdf_to_mjcf.cc
  robot/robot.cc
  robot/posture_metrics.cc
  robot/mrm_gradient.cc
  robot/panda_inverse_kinematics.cc
  robot/self_motion.cc
  robot/trajectory_check.cc
  robot/mjcf_robot.cc
)
target_include_directories(mrms_robot PUBLIC ${PROJECT_SOURCE_DIR} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(mrms_robot PUBLIC mrms_metrics mujoco::mujoco ${urdfdom_LIBRARIES} PRIVATE tinyxml2::tinyxml2)

add_subdirectory(io)
