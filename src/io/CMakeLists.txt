# Reading user files strictly (YAML documents and their sections) and the record of a
# result folder (manifest.json): below sim/, for every tool and library that reads
# settings or results.
add_library(mrms_io STATIC result_manifest.cc)
target_include_directories(mrms_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_io PUBLIC mrms_metrics yaml-cpp nlohmann_json::nlohmann_json PRIVATE mrms_options)
