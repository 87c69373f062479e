# Tests of sim/report: the report text (pure), the explanation, the map folder, the
# trajectory plot, and collide --render end to end (needs ffmpeg, ffprobe and gnuplot on
# PATH; renders with OSMesa, no display).
set(mrms_report_test_sources report_writer_test.cc explain_report_test.cc map_report_test.cc trajectory_plot_test.cc)
if(MRMS_WITH_RENDERING)
  list(APPEND mrms_report_test_sources collide_render_test.cc)
endif()
mrms_add_test(report_tests ${mrms_report_test_sources} LIBS mrms_report mrms_tool_common)
add_dependencies(report_tests collide)
if(MRMS_WITH_RENDERING)
  # report.html in headless Chromium: every clip's metadata, every image, a screenshot; and
  # broken copies of the folder are refused (the check can fail). Needs chromium, ffmpeg.
  find_program(MRMS_CHROMIUM chromium)
  find_package(Python3 COMPONENTS Interpreter)
  if(MRMS_CHROMIUM AND Python3_Interpreter_FOUND)
    add_test(NAME ReportBrowserTest.ReportPlaysInChromium
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
              --collide ${PROJECT_BINARY_DIR}/bin/collide)
    set_tests_properties(ReportBrowserTest.ReportPlaysInChromium PROPERTIES LABELS report TIMEOUT 300)
  endif()
endif()
