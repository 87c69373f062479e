# Rendering and plotting layer: off-screen MuJoCo frames (OSMesa), MP4 clips (ffmpeg),
# PNG stills (libpng) and report plots (gnuplot).

find_package(PNG REQUIRED)

add_library(mrms_render STATIC
  clip_timeline.cc
  free_camera.cc
  frame_renderer.cc
  image.cc
  plot.cc
  png_writer.cc
  subprocess.cc
  video_encoder.cc)
target_include_directories(mrms_render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(mrms_render PUBLIC cxx_std_20)
target_link_libraries(mrms_render
  PUBLIC mujoco::mujoco mrms_metrics
  PRIVATE mrms_options PNG::PNG)

if(MRMS_WITH_RENDERING)
  # Mesa's software OpenGL; MuJoCo's GL loader finds OSMesaGetProcAddress in the process,
  # so the library must be linked into every binary that renders (and libGL must not be)
  find_library(MRMS_OSMESA_LIBRARY NAMES OSMesa REQUIRED)
  find_path(MRMS_OSMESA_INCLUDE_DIR NAMES GL/osmesa.h REQUIRED)
  target_sources(mrms_render PRIVATE offscreen_context.cc)
  target_include_directories(mrms_render PRIVATE ${MRMS_OSMESA_INCLUDE_DIR})
  target_link_libraries(mrms_render PRIVATE ${MRMS_OSMESA_LIBRARY})
else()
  # plots, PNG and the encoder stay; an OffscreenContext cannot be made
  target_sources(mrms_render PRIVATE offscreen_context_disabled.cc)
endif()
