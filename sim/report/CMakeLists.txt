# report: what collide writes besides its numbers - clips and stills of a replay (via
# sim/render), force and Table I plots (gnuplot), report.md / report.html.
add_library(mrms_report STATIC
  clip_frame.cc
  replay_clip.cc
  replay_plots.cc
  report_document.cc
  report_writer.cc
  run_report.cc
  map_report.cc
  identification_report.cc
  explain_report.cc
  trajectory_plot.cc)
target_include_directories(mrms_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_report PUBLIC mrms_collide mrms_studies mrms_render PRIVATE mrms_options)
