mrms_add_test(mrm_cli_test mrm_cli_test.cc LIBS mrms_robot nlohmann_json::nlohmann_json)
add_dependencies(mrm_cli_test mrm)
