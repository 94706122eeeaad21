# Sun room: NREL SPA against the published example, sunrise/sunset, ΔT, time parsing.
hillshadow_add_unit_test(hillshadow_sun_tests
  tests/unit/test_sun_spa.cpp
  tests/unit/test_sun_time.cpp
)
