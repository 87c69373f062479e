# Reading user files strictly (YAML documents and their sections): below sim/, for every
# tool and library that reads settings. Header-only.
add_library(mrms_io INTERFACE)
target_include_directories(mrms_io INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_io INTERFACE mrms_metrics yaml-cpp)
