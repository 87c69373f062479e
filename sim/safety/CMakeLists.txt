# safety: the ISO/TS 15066 check (library mrms_safety): which body regions, a simulated
# strike of a region against its permissible force, and the largest safe speed.
add_library(mrms_safety STATIC
  regions.cc
  strike_check.cc
  vmax_search.cc
)
target_include_directories(mrms_safety PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_safety PUBLIC mrms_collide PRIVATE mrms_options)
