cmake_minimum_required(VERSION 3.22)
project(mrm_suite VERSION 0.1.0 LANGUAGES C CXX)

# Reflected-mass safety suite: metrics core (src/), simulation layer (sim/), tools and tests.

option(MRMS_BUILD_TESTS "Build the unit tests" ON)
option(MRMS_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
# Sanitizer build of everything (libraries, tools, tests), e.g. -DMRMS_SANITIZE=address,undefined
# (the CI's build-asan). Findings abort (no recovery), so a sanitizer report fails the test.
set(MRMS_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for all targets (empty: none)")
# libFuzzer targets of tests/fuzz/ (clang only): every library is compiled with the fuzzer's
# coverage instrumentation and ASan + UBSan.
option(MRMS_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# every tool lands in build/bin
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED)

if(MRMS_SANITIZE)
  add_compile_options(-fsanitize=${MRMS_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${MRMS_SANITIZE})
  if(MRMS_SANITIZE MATCHES "undefined" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC leaves this check out of "undefined" (clang includes it): a double outside the
    # range of the integer it is converted to
    add_compile_options(-fsanitize=float-cast-overflow)
    add_link_options(-fsanitize=float-cast-overflow)
  endif()
endif()
if(MRMS_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MRMS_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# project-wide warnings and language level, applied per target
add_library(mrms_options INTERFACE)
target_compile_features(mrms_options INTERFACE cxx_std_20)
target_compile_options(mrms_options INTERFACE -Wall -Wextra -Wpedantic)

# where the shipped model and experiment files live (tools also accept other paths)
target_compile_definitions(mrms_options INTERFACE
  MRMS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  MRMS_VERSION="${PROJECT_VERSION}")

add_subdirectory(src)
add_subdirectory(sim)

if(MRMS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# fuzz targets (MRMS_BUILD_FUZZERS) and their regression tests (MRMS_BUILD_TESTS)
if(MRMS_BUILD_TESTS OR MRMS_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(MRMS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/benchmarks)
endif()
