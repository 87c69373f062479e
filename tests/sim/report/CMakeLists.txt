# Tests of sim/report: the report text (pure), the explanation, the map folder, the
# trajectory plot, and collide --render end to end (needs ffmpeg, ffprobe and gnuplot on
# PATH; renders with OSMesa, no display).
set(mrms_report_test_sources report_writer_test.cc explain_report_test.cc map_report_test.cc trajectory_plot_test.cc)
if(MRMS_WITH_RENDERING)
  list(APPEND mrms_report_test_sources collide_render_test.cc)
endif()
mrms_add_test(report_tests ${mrms_report_test_sources} LIBS mrms_report mrms_tool_common)
add_dependencies(report_tests collide)
