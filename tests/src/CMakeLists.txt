mrms_add_test(carlson_test metrics/carlson_test.cc LIBS mrms_metrics)
mrms_add_test(quadrature_test metrics/quadrature_test.cc LIBS mrms_metrics)
mrms_add_test(brent_test metrics/brent_test.cc LIBS mrms_metrics)
mrms_add_test(reflected_mass_test metrics/reflected_mass_test.cc LIBS mrms_metrics)
mrms_add_test(symmetric_eigen3_test metrics/symmetric_eigen3_test.cc LIBS mrms_metrics)
mrms_add_test(collision_force_test metrics/collision_force_test.cc LIBS mrms_metrics)
mrms_add_test(iso15066_test metrics/iso15066_test.cc LIBS mrms_metrics)
mrms_add_test(chain_dynamics_test metrics/chain_dynamics_test.cc LIBS mrms_robot)
mrms_add_test(urdf_to_mjcf_test robot/urdf_to_mjcf_test.cc LIBS mrms_robot)
mrms_add_test(robot_test robot/robot_test.cc LIBS mrms_robot)
mrms_add_test(mujoco_adapter_test robot/mujoco_adapter_test.cc LIBS mrms_mujoco)
mrms_add_test(mrm_gradient_test robot/mrm_gradient_test.cc LIBS mrms_robot)
mrms_add_test(self_motion_test robot/self_motion_test.cc LIBS mrms_robot)

# Independent dynamics route: orocos-KDL fed from the same URDF by kdl_parser.
# Debian's KDL is built without -march=native; this target must not use it either
# (Eigen alignment ABI), and the project does not.
find_library(MRMS_KDL_LIB orocos-kdl)
find_library(MRMS_KDL_PARSER_LIB kdl_parser)
if(MRMS_KDL_LIB AND MRMS_KDL_PARSER_LIB)
  mrms_add_test(robot_kdl_test robot/robot_kdl_test.cc LIBS mrms_robot ${MRMS_KDL_PARSER_LIB} ${MRMS_KDL_LIB})
else()
  message(WARNING "orocos-KDL / kdl_parser not found: the KDL cross-check test is not built")
endif()

# src/common: parsing, UTF-8, staged output
mrms_add_test(parse_test common/parse_test.cc LIBS mrms_metrics)
mrms_add_test(utf8_test common/utf8_test.cc LIBS mrms_metrics nlohmann_json::nlohmann_json)
mrms_add_test(staged_output_test common/staged_output_test.cc LIBS mrms_metrics)
mrms_add_test(errors_test common/errors_test.cc LIBS mrms_metrics)
# the run-time data folder; one case runs a copy of the mrm tool away from the build tree
mrms_add_test(data_path_test common/data_path_test.cc LIBS mrms_metrics)
add_dependencies(data_path_test mrm)
# the MuJoCo guard every test runs under (tests/support/)
mrms_add_test(mujoco_test_guard_test ${PROJECT_SOURCE_DIR}/tests/support/mujoco_test_guard_test.cc)
