# Tests of sim/report: the report text (pure) and collide --render end to end (needs
# ffmpeg, ffprobe and gnuplot on PATH; renders with OSMesa, no display).
mrms_add_test(report_writer_test report_writer_test.cc LIBS mrms_report)
if(MRMS_WITH_RENDERING)
  mrms_add_test(collide_render_test collide_render_test.cc LIBS mrms_report)
endif()
mrms_add_test(explain_report_test explain_report_test.cc LIBS mrms_report mrms_tool_common)
mrms_add_test(map_report_test map_report_test.cc LIBS mrms_report mrms_tool_common)
