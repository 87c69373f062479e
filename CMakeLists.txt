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
# Off-screen rendering (OSMesa): collide --render's clips and stills, render_bench. OFF
# builds everything else without OSMesa; collide --render then fails with a message.
option(MRMS_WITH_RENDERING "Build the OSMesa off-screen renderer" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# every tool lands in build/bin
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# MuJoCo's C API and data layout drift between versions (mj_fullM's arguments, the sparse
# factor qLD that src/robot/mujoco_adapter.cc reads): the suite is tested with 2.2.2.
find_package(mujoco 2.2.2...<2.3 QUIET)
if(NOT mujoco_FOUND)
  message(FATAL_ERROR "mrm_suite needs MuJoCo 2.2.x (tested with 2.2.2, Debian 12's libmujoco-dev); "
    "found: ${mujoco_CONSIDERED_VERSIONS} ${mujoco_CONSIDERED_CONFIGS}. "
    "src/robot/mujoco_adapter.cc reads MuJoCo's sparse factor layout, which later versions change.")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED)

if(MRMS_SANITIZE)
  # -O1 (after the build type's -O3, so it wins): the usual level for sanitizer builds,
  # about twice as fast to compile; -g1: line tables, enough for the reports' stack traces
  add_compile_options(-fsanitize=${MRMS_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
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

# Every library is position-independent: the Python module (sim/python) links them into a
# shared object, and one set of flags lets all of them share one precompiled header.
# -fno-semantic-interposition keeps GCC inlining within a library as without -fPIC.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# project-wide warnings and language level, applied per target
add_library(mrms_options INTERFACE)
target_compile_features(mrms_options INTERFACE cxx_std_20)
target_compile_options(mrms_options INTERFACE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)

# Precompiled headers: the heavy third-party headers most sources include (Eigen, MuJoCo,
# nlohmann/json, yaml-cpp, CLI11; GoogleTest for the tests) are parsed once per build tree,
# not once per source file: parsing them is most of a source file's compile time here.
# mrms_precompile_headers(TARGET) gives a library or tool target the library PCH (built by
# the object library mrms_pch, whose flags every library shares); the tests build their own
# (tests/CMakeLists.txt). The sources still include what they use: the PCH only makes it
# cheap. OFF for a compiler or tool that cannot use them.
option(MRMS_PRECOMPILED_HEADERS "Precompile Eigen, MuJoCo, nlohmann/json, yaml-cpp, CLI11 (and GoogleTest) once per build" ON)
set(MRMS_PCH_HEADERS
  <algorithm> <cmath> <cstdio> <filesystem> <functional> <map> <memory> <optional> <set> <sstream>
  <string> <utility> <vector>
  <Eigen/Core> <Eigen/Geometry> <Eigen/Dense> <mujoco/mujoco.h> <nlohmann/json.hpp> <yaml-cpp/yaml.h>)
function(mrms_precompile_headers target)
  if(MRMS_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM mrms_pch)
  endif()
endfunction()

# No path of the source tree is compiled into the libraries or tools: they find models/
# and experiments/ at run time (src/common/data_path.h) in share/mrm_suite next to their
# bin/ folder. The build tree gets that folder as links to the sources, the installed tree
# a copy. The two folder names are fixed (data_path.cc looks for ../share/mrm_suite from
# bin/). The tests read their inputs from MRMS_SOURCE_DIR, defined for them alone
# (tests/CMakeLists.txt).
include(GNUInstallDirs)
set(MRMS_BIN_INSTALL_DIR bin)
set(MRMS_DATA_INSTALL_DIR share/mrm_suite)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/${MRMS_DATA_INSTALL_DIR})
foreach(d models experiments)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${d} ${PROJECT_BINARY_DIR}/${MRMS_DATA_INSTALL_DIR}/${d} SYMBOLIC)
endforeach()

# before the subdirectories: sim/examples registers its programs as tests
if(MRMS_BUILD_TESTS)
  enable_testing()
endif()
if(MRMS_PRECOMPILED_HEADERS)
  # an object library of one empty source whose only product is the PCH the libraries reuse
  file(WRITE ${PROJECT_BINARY_DIR}/generated/pch.cc "// the library PCH's own source (CMakeLists.txt)\n")
  add_library(mrms_pch OBJECT ${PROJECT_BINARY_DIR}/generated/pch.cc)
  target_link_libraries(mrms_pch PRIVATE mrms_options Eigen3::Eigen mujoco::mujoco nlohmann_json::nlohmann_json yaml-cpp)
  target_precompile_headers(mrms_pch PRIVATE ${MRMS_PCH_HEADERS})
endif()
add_subdirectory(src)
add_subdirectory(sim)
# every library but mrms_common (standard library only) compiles with the library PCH
foreach(t mrms_io mrms_metrics mrms_mujoco mrms_robot mrms_render mrms_collide mrms_studies mrms_safety mrms_report
          mrms_workspace mrms_tool_common mrms_motion)
  mrms_precompile_headers(${t})
endforeach()
# the tools' own sources: executables compile position-independent for an executable
# (-fPIE), which the libraries' PCH (-fPIC) does not serve, so the first tool builds the
# same headers once for the others
if(MRMS_PRECOMPILED_HEADERS)
  target_precompile_headers(mrm PRIVATE ${MRMS_PCH_HEADERS})
  foreach(t collide cube motion)
    target_precompile_headers(${t} REUSE_FROM mrm)
  endforeach()
endif()

# install: the tools, the shipped data, and the metrics core as a CMake package
# (src/CMakeLists.txt: find_package(mrm_suite) gives mrms::metrics and mrms::robot)
install(TARGETS mrm collide cube motion RUNTIME DESTINATION ${MRMS_BIN_INSTALL_DIR})
install(DIRECTORY models experiments DESTINATION ${MRMS_DATA_INSTALL_DIR})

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
