# Tests of the rendering and plotting layer (sim/render). They need ffmpeg, ffprobe and
# gnuplot on PATH and render with OSMesa, so no display is required.

mrms_add_test(clip_timeline_test clip_timeline_test.cc LIBS mrms_render mrms_mujoco)
mrms_add_test(line_plot_test line_plot_test.cc LIBS mrms_render mrms_mujoco)
mrms_add_test(free_camera_test free_camera_test.cc LIBS mrms_render mrms_mujoco)
mrms_add_test(png_writer_test png_writer_test.cc LIBS mrms_render mrms_mujoco)
mrms_add_test(plot_test plot_test.cc LIBS mrms_render mrms_mujoco)
mrms_add_test(trajectory_plot_test trajectory_plot_test.cc LIBS mrms_render mrms_mujoco)
mrms_add_test(video_encoder_test video_encoder_test.cc LIBS mrms_render mrms_mujoco nlohmann_json::nlohmann_json)

if(MRMS_WITH_RENDERING)
mrms_add_test(frame_renderer_test frame_renderer_test.cc LIBS mrms_render mrms_mujoco)

# the rendering tests again in a binary that also links libGL ahead of OSMesa, so that
# libGL's gl* symbols win: the render layer must still reach OSMesa (offscreen_context.h)
find_library(MRMS_LIBGL_LIBRARY NAMES GL)
if(MRMS_LIBGL_LIBRARY)
  mrms_add_test(frame_renderer_with_libgl_test frame_renderer_test.cc
    LIBS ${MRMS_LIBGL_LIBRARY} mrms_render mrms_robot)
  # keep libGL although nothing references it, as a viewer linked in would
  target_link_options(frame_renderer_with_libgl_test PRIVATE "LINKER:--no-as-needed")
endif()

# throughput check, not a test: renders and encodes a 640x480 clip and prints frames/s
add_executable(render_bench ${PROJECT_SOURCE_DIR}/tests/benchmarks/render_benchmark.cc)
target_link_libraries(render_bench PRIVATE mrms_render mrms_tool_common mrms_options)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR})
mrms_add_test(render_bench_cli_test render_bench_cli_test.cc)
add_dependencies(render_bench_cli_test render_bench)
endif()
