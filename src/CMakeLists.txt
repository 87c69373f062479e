# Metrics core: reflected mass, MRM, GIM, forces (metrics/, Eigen only) and the robot
# model behind a thin MuJoCo adapter (robot/), over what every layer shares (common/). No
# simulation loop, rig or output format. Installed and exported as mrms::common,
# mrms::metrics, mrms::robot (and mrms::mujoco, which robot uses).

set(MRMS_BUILD_INFO_CC ${PROJECT_BINARY_DIR}/generated/build_info.cc)
# the file exists before the first build (the target below keeps it current)
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${MRMS_BUILD_INFO_CC}
                -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/common/write_build_info.cmake)

# What every layer shares, standard library only: errors and exit codes, strict parsing,
# UTF-8, staged output, number formatting, result tables, sharded tables, the data folder
# and the suite's version (build_info.h, written at build time from git).
add_library(mrms_common STATIC
  common/errors.cc
  common/data_path.cc
  common/parse.cc
  common/utf8.cc
  common/text_file.cc
  common/staged_output.cc
  common/folder_lock.cc
  common/sharded_table.cc
  common/xml_escape.cc
  common/number_format.cc
  common/result_table.cc
  common/parallel_for.cc
  ${MRMS_BUILD_INFO_CC}
)
# the version and git description of the sources, rewritten on every build only when it
# changed (src/common/write_build_info.cmake), so a commit relinks but does not recompile
add_custom_target(mrms_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${MRMS_BUILD_INFO_CC}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/common/write_build_info.cmake
  BYPRODUCTS ${MRMS_BUILD_INFO_CC}
  COMMENT "" VERBATIM)
add_dependencies(mrms_common mrms_build_info)

# The metrics core: reflected mass, MRM, GIM, forces; Eigen only (and src/common).
add_library(mrms_metrics STATIC
  metrics/carlson.cc
  metrics/quadrature.cc
  metrics/reflected_mass.cc
  metrics/collision_force.cc
  metrics/iso15066.cc
  metrics/chain_dynamics.cc
  metrics/symmetric_eigen3.cc
  metrics/brent.cc
  metrics/mass_properties.cc
  metrics/path_parametrisation.cc
)
# Headers are included as "src/metrics/reflected_mass.h": the source root in the build
# tree, include/mrm_suite in the installed one.
foreach(t mrms_common mrms_metrics)
  target_include_directories(${t} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mrm_suite>)
  target_compile_features(${t} PUBLIC cxx_std_20)
endforeach()
# The project's warnings (mrms_options) reach the project's own targets only: an installed
# consumer gets the include path, C++20 and the dependencies.
target_link_libraries(mrms_common PUBLIC Threads::Threads $<BUILD_INTERFACE:mrms_options>)
target_link_libraries(mrms_metrics PUBLIC mrms_common Eigen3::Eigen $<BUILD_INTERFACE:mrms_options>)

# MuJoCo behind one adapter: the only target of src/ that calls mj_* or reads MuJoCo's
# data layout (robot/mujoco_adapter.h)
add_library(mrms_mujoco STATIC robot/mujoco_adapter.cc)
target_include_directories(mrms_mujoco PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mrm_suite>)
target_link_libraries(mrms_mujoco PUBLIC mrms_metrics mujoco::mujoco)

add_library(mrms_robot STATIC
  robot/mjcf_element.cc
  robot/urdf_to_mjcf.cc
  robot/robot.cc
  robot/posture_metrics.cc
  robot/mrm_gradient.cc
  robot/panda_inverse_kinematics.cc
  robot/self_motion.cc
  robot/trajectory_check.cc
  robot/mjcf_robot.cc
  robot/mjcf_dialect.cc
  robot/xml_document.cc
)
target_include_directories(mrms_robot PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mrm_suite>)
target_link_libraries(mrms_robot
  PUBLIC mrms_metrics mrms_mujoco
  PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2)

set_target_properties(mrms_common PROPERTIES EXPORT_NAME common)
set_target_properties(mrms_metrics PROPERTIES EXPORT_NAME metrics)
set_target_properties(mrms_robot PROPERTIES EXPORT_NAME robot)
set_target_properties(mrms_mujoco PROPERTIES EXPORT_NAME mujoco)
# the same names in the build tree (sim/examples use them as a consumer would)
add_library(mrms::common ALIAS mrms_common)
add_library(mrms::metrics ALIAS mrms_metrics)
add_library(mrms::robot ALIAS mrms_robot)
add_library(mrms::mujoco ALIAS mrms_mujoco)

# ---- install: libraries, headers, CMake package ----------------------------------------
include(CMakePackageConfigHelpers)
set(MRMS_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mrm_suite)
install(TARGETS mrms_common mrms_metrics mrms_mujoco mrms_robot EXPORT mrm_suite_targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY common metrics robot DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mrm_suite/src
  FILES_MATCHING PATTERN "*.h")
install(EXPORT mrm_suite_targets NAMESPACE mrms:: FILE mrm_suite-targets.cmake
  DESTINATION ${MRMS_CMAKE_INSTALL_DIR})
configure_package_config_file(mrm_suite-config.cmake.in
  ${PROJECT_BINARY_DIR}/mrm_suite-config.cmake
  INSTALL_DESTINATION ${MRMS_CMAKE_INSTALL_DIR}
  PATH_VARS MRMS_DATA_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mrm_suite-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mrm_suite-config.cmake ${PROJECT_BINARY_DIR}/mrm_suite-config-version.cmake
  DESTINATION ${MRMS_CMAKE_INSTALL_DIR})

add_subdirectory(io)
