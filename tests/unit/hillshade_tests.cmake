# Hillshade kernel tests: gdaldem as the oracle (shared and synthetic DEMs), cast-shadow blending.
hillshadow_add_unit_test(hillshadow_hillshade_tests
  tests/unit/test_hillshade_oracle.cpp
  tests/unit/test_hillshade_gdaldem.cpp
  tests/unit/test_hillshade_synthetic.cpp
  tests/unit/test_hillshade_shadows.cpp
  tests/unit/test_hillshade_api.cpp
)
