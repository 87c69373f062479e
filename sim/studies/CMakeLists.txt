# studies: why the replay differs from Table I (library mrms_studies): the registry of the
# experiment's unknowns, the compared peaks as a function of them, their sensitivity,
# identification and calibration, and the direction map (its settings, computing, files).
add_library(mrms_studies STATIC
  unknowns.cc
  peak_model.cc
  sensitivity.cc
  identification.cc
  calibrate.cc
  direction_map_config.cc
  direction_map.cc
  direction_map_files.cc
)
target_include_directories(mrms_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_studies PUBLIC mrms_collide NLopt::nlopt Threads::Threads PRIVATE mrms_options)
