# Core algorithm tests: exactness of every CPU backend against the reference ray cast.
hillshadow_add_unit_test(hillshadow_core_tests
  tests/unit/test_core_exactness.cpp
  tests/unit/test_core_kernels.cpp
  tests/unit/test_core_links.cpp
  tests/unit/test_threads.cpp
  tests/unit/test_core_octant.cpp
  tests/unit/test_core_real_dems.cpp
  tests/unit/test_core_windows.cpp
  tests/unit/test_core_shadow_lines.cpp
  tests/unit/test_series.cpp
  tests/unit/test_above_ground.cpp
  tests/unit/test_beam.cpp
  tests/unit/test_sky.cpp
  tests/unit/test_points.cpp
)
