# Tests of the rendering and plotting layer (sim/render). They need ffmpeg, ffprobe and
# gnuplot on PATH and render with OSMesa, so no display is required.
set(mrms_render_test_sources
  clip_timeline_test.cc
  free_camera_test.cc
  png_writer_test.cc
  plot_test.cc
  video_encoder_test.cc)
if(MRMS_WITH_RENDERING)
  list(APPEND mrms_render_test_sources frame_renderer_test.cc render_bench_cli_test.cc)
endif()
mrms_add_test(render_tests ${mrms_render_test_sources} LIBS mrms_render mrms_mujoco nlohmann_json::nlohmann_json)

if(MRMS_WITH_RENDERING)
  # throughput check, not a test: renders and encodes a 640x480 clip and prints frames/s
  add_executable(render_bench ${PROJECT_SOURCE_DIR}/tests/benchmarks/render_benchmark.cc)
  target_link_libraries(render_bench PRIVATE mrms_render mrms_tool_common mrms_options)
  target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(render_tests render_bench)

  # the rendering tests again in a binary that also links libGL ahead of OSMesa, so that
  # libGL's gl* symbols win: the render layer must still reach OSMesa (offscreen_context.h).
  # A question of link order, not of memory safety: the sanitizer build leaves it out.
  option(MRMS_TEST_LIBGL "Build the rendering tests linked against libGL as well" ON)
  find_library(MRMS_LIBGL_LIBRARY NAMES GL)
  if(MRMS_LIBGL_LIBRARY AND MRMS_TEST_LIBGL)
    mrms_add_test(render_with_libgl_tests frame_renderer_test.cc
      LIBS ${MRMS_LIBGL_LIBRARY} mrms_render mrms_robot)
    # keep libGL although nothing references it, as a viewer linked in would
    target_link_options(render_with_libgl_tests PRIVATE "LINKER:--no-as-needed")
  endif()
endif()
