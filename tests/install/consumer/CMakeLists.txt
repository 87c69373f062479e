# A project of someone else's that uses the installed metrics core: what a user of the
# package writes (tests/install/check.sh builds it against an installed tree).
cmake_minimum_required(VERSION 3.22)
project(mrm_suite_consumer LANGUAGES CXX)

find_package(mrm_suite 0.1 REQUIRED)

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE mrms::metrics mrms::robot)
# the shipped Panda of the installed tree, named by the package
target_compile_definitions(consumer PRIVATE CONSUMER_DATA_DIR="${mrm_suite_DATA_DIR}")
