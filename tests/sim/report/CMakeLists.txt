# Tests of sim/report: the report text (pure) and collide --render end to end (needs
# ffmpeg, ffprobe and gnuplot on PATH; renders with OSMesa, no display).
mrms_add_test(report_writer_test report_writer_test.cc LIBS mrms_report)
if(MRMS_WITH_RENDERING)
  mrms_add_test(collide_render_test collide_render_test.cc LIBS mrms_report)
endif()
mrms_add_test(explain_report_test explain_report_test.cc LIBS mrms_report mrms_tool_common)
mrms_add_test(map_report_test map_report_test.cc LIBS mrms_report mrms_tool_common)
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
