# CPU backend room: OpenMP passes and queries.
list(APPEND HILLSHADOW_SOURCES
  src/cpu/cpu_backend.cpp
  src/cpu/shadow_mask.cpp
  src/cpu/earth_mask.cpp
  src/cpu/earth_beam.cpp
  src/cpu/sky_sums.cpp
  src/cpu/series.cpp
  src/cpu/points.cpp
  src/cpu/horizon.cpp
  src/cpu/horizon_angle.cpp
  src/cpu/skyview.cpp
)
# The beam sums select between computed values (c > 0 ? c : 0): under -ftrapping-math (the
# default) GCC does not if-convert a comparison that could trap, so the loop stayed scalar.
# Nothing here enables floating-point traps; results are unchanged (no reassociation).
set_source_files_properties(src/cpu/series.cpp src/cpu/earth_beam.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
