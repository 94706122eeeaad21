# Geodesy room: the CRS room (PROJ) against GeoConvert, GeodSolve, GeographicLib, proj -V and gdaltransform.
hillshadow_add_unit_test(hillshadow_geodesy_tests
  tests/unit/test_geodesy_support.cpp
  tests/unit/test_geodesy_crs.cpp
  tests/unit/test_geodesy_projections.cpp
  tests/unit/test_geodesy_dems.cpp
  tests/unit/test_geodesy_proj.cpp
  tests/unit/test_earth.cpp
)
