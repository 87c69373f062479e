# Benchmarks (Google Benchmark), built with -DMRMS_BUILD_BENCHMARKS=ON; not tests.
add_executable(metrics_benchmark metrics_benchmark.cc)
target_include_directories(metrics_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(metrics_benchmark PRIVATE mrms_robot benchmark::benchmark)
find_library(MRMS_BENCH_KDL_LIB orocos-kdl)
find_library(MRMS_BENCH_KDL_PARSER_LIB kdl_parser)
if(MRMS_BENCH_KDL_LIB AND MRMS_BENCH_KDL_PARSER_LIB)
  target_compile_definitions(metrics_benchmark PRIVATE MRMS_HAVE_KDL=1)
  target_link_libraries(metrics_benchmark PRIVATE ${MRMS_BENCH_KDL_PARSER_LIB} ${MRMS_BENCH_KDL_LIB})
endif()

add_executable(trajectory_benchmark trajectory_benchmark.cc)
target_include_directories(trajectory_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(trajectory_benchmark PRIVATE mrms_robot benchmark::benchmark)

add_executable(motion_benchmark motion_benchmark.cc)
target_include_directories(motion_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(motion_benchmark PRIVATE mrms_motion benchmark::benchmark)
