# CPU backend room: OpenMP passes and queries.
list(APPEND HILLSHADOW_SOURCES
  src/cpu/cpu_backend.cpp
  src/cpu/shadow_mask.cpp
  src/cpu/series.cpp
  src/cpu/points.cpp
)
