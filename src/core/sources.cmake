# Core algorithm room: pure, no I/O.
list(APPEND HILLSHADOW_SOURCES
  src/core/canonical.cpp
  src/core/reach.cpp
  src/core/earth_frame.cpp
  src/core/horizon.cpp
  src/core/skyview.cpp
  src/core/smap_classify.cpp
  src/core/smap_links.cpp
  src/core/smap_query.cpp
)
list(APPEND HILLSHADOW_SOURCES src/core/hillshade.cpp)
