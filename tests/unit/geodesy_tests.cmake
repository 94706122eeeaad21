# Geodesy room: the CRS model against GeoConvert, GeodSolve, PROJ and gdaltransform.
hillshadow_add_unit_test(hillshadow_geodesy_tests
  tests/unit/test_geodesy_support.cpp
  tests/unit/test_geodesy_crs.cpp
  tests/unit/test_geodesy_projections.cpp
  tests/unit/test_geodesy_dems.cpp
)
