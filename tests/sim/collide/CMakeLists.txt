# gtest suites are prefixed collide_ so that `ctest -R collide` selects exactly these
mrms_add_test(cover_law_test cover_law_test.cc LIBS mrms_collide)
mrms_add_test(cover_contact_test cover_contact_test.cc LIBS mrms_collide)
mrms_add_test(experiment_config_test experiment_config_test.cc LIBS mrms_collide)
mrms_add_test(replay_test replay_test.cc LIBS mrms_collide)
mrms_add_test(collide_cli_test collide_cli_test.cc LIBS mrms_collide)
mrms_add_test(unknowns_test unknowns_test.cc LIBS mrms_collide)
mrms_add_test(sensitivity_test sensitivity_test.cc LIBS mrms_collide)
mrms_add_test(identification_test identification_test.cc LIBS mrms_collide)
