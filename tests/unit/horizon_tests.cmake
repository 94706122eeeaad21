# Horizons and sky view: sweep == brute force, horizon > altitude == the mask (flat and real
# Earth), the analytic cases.
hillshadow_add_unit_test(hillshadow_horizon_tests
  tests/unit/test_geodesy_support.cpp
  tests/unit/test_horizon.cpp
)
