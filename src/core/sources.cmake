# Core algorithm room: pure, no I/O.
list(APPEND HILLSHADOW_SOURCES
  src/core/canonical.cpp
  src/core/reach.cpp
  src/core/earth_frame.cpp
  src/core/horizon.cpp
  src/core/horizon_row.cpp
  src/core/skyview.cpp
  src/core/smap_classify.cpp
  src/core/smap_links.cpp
  src/core/smap_query.cpp
  src/core/shadow_lines.cpp
)
list(APPEND HILLSHADOW_SOURCES src/core/hillshade.cpp)
# The horizon's near lines select the best slope per point (above ? slope : best): as for the
# series' beam sums (src/cpu/sources.cmake), GCC keeps such a loop scalar under
# -ftrapping-math; nothing here enables floating-point traps, and results are unchanged.
set_source_files_properties(src/core/horizon_row.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
