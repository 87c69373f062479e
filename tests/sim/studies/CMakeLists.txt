# Tests of sim/studies: unknowns, sensitivity, identification, the direction map.
mrms_add_test(studies_tests
  unknowns_test.cc
  sensitivity_test.cc
  identification_test.cc
  direction_map_test.cc
  LIBS mrms_studies mrms_tool_common)
