# One test executable per folder of src/ (label: the folder, `ctest -L metrics`).

# src/common: parsing, UTF-8, staged output, tables, the data folder, the version; and the
# MuJoCo guard every test runs under (tests/support/)
mrms_add_test(common_tests
  common/parse_test.cc
  common/utf8_test.cc
  common/staged_output_test.cc
  common/sharded_table_test.cc
  common/result_table_test.cc
  common/errors_test.cc
  common/build_info_test.cc
  common/parallel_for_test.cc
  common/number_format_test.cc
  common/data_path_test.cc
  ${PROJECT_SOURCE_DIR}/tests/support/mujoco_test_guard_test.cc
  LIBS mrms_common nlohmann_json::nlohmann_json)
# data_path_test runs a copy of the mrm tool away from the build tree
add_dependencies(common_tests mrm)

mrms_add_test(io_tests io/yaml_file_test.cc io/yaml_section_test.cc LIBS mrms_io)

# chain_dynamics_test checks the chain route against the robot's MuJoCo model
mrms_add_test(metrics_tests
  metrics/carlson_test.cc
  metrics/quadrature_test.cc
  metrics/brent_test.cc
  metrics/mass_properties_test.cc
  metrics/reflected_mass_test.cc
  metrics/symmetric_eigen3_test.cc
  metrics/collision_force_test.cc
  metrics/iso15066_test.cc
  metrics/chain_dynamics_test.cc
  metrics/path_parametrisation_test.cc
  LIBS mrms_robot)

set(mrms_robot_test_sources
  robot/mjcf_element_test.cc
  robot/urdf_to_mjcf_test.cc
  robot/robot_test.cc
  robot/mujoco_adapter_test.cc
  robot/mrm_gradient_test.cc
  robot/trajectory_check_test.cc
  robot/mjcf_robot_test.cc
  robot/mjcf_dialect_test.cc
  robot/reference_arms_test.cc
  robot/self_motion_test.cc)
set(mrms_robot_test_libs mrms_robot)
# Independent dynamics route: orocos-KDL fed from the same URDF by kdl_parser.
# Debian's KDL is built without -march=native; this target must not use it either
# (Eigen alignment ABI), and the project does not.
find_library(MRMS_KDL_LIB orocos-kdl)
find_library(MRMS_KDL_PARSER_LIB kdl_parser)
if(MRMS_KDL_LIB AND MRMS_KDL_PARSER_LIB)
  list(APPEND mrms_robot_test_sources robot/robot_kdl_test.cc)
  list(APPEND mrms_robot_test_libs ${MRMS_KDL_PARSER_LIB} ${MRMS_KDL_LIB})
else()
  message(WARNING "orocos-KDL / kdl_parser not found: the KDL cross-check test is not built")
endif()
mrms_add_test(robot_tests ${mrms_robot_test_sources} LIBS ${mrms_robot_test_libs})
